// Agents on several hosts: what travels between teamd processes (an Envelope), the transport
// the runtime sends it through, and the events the runtime receives back (docs/distributed.md).
#pragma once

#include <teamd/expected.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace teamd {

// One message or control request between hosts. Plain data; the wire form is encode().
struct Envelope {
  enum class Kind : std::uint8_t {
    message = 0,       // an agent's message (every performative, answers included)
    kill_agent = 1,    // .kill_agent of an agent on the receiving host (receiver: its name)
    create_agent = 2,  // teamd.create_agent_at: receiver is the new name, content its source file
    stop_mas = 3,      // .stopMAS: the receiving host ends with `status` after `deadline_ms`
  };
  Kind kind = Kind::message;
  std::string from_host, to_host;
  std::string sender, receiver;  // agent names
  std::string performative;      // message: tell, achieve, askOne, tellHow ...
  std::string content;           // message: the term as AgentSpeak text; create_agent: the source
  std::string message_id, in_reply_to;
  int status = 0;
  double deadline_ms = 0;
};

// The wire form: length-prefixed fields, any bytes in any field. decode() of anything that
// encode() did not make is nullopt.
std::string encode(const Envelope& envelope);
std::optional<Envelope> decode(std::string_view bytes);

// A host's announcement: up with its agents, or gone (ended, died, cut off).
struct HostPresence {
  std::string host;
  bool up = false;
  std::vector<std::string> agents;
  int ended_status = -1;  // a host that ended by itself: its exit status; else -1
};

// A host's directory facilitator registrations (.df_register): (agent, service) pairs.
using DirectoryEntries = std::vector<std::pair<std::string, std::string>>;

// The runtime's side, called by a transport on its own thread(s).
class TransportEvents {
 public:
  // Exactly once per envelope sent to this host, in the order each sending host sent them.
  virtual void received(const Envelope& envelope) = 0;
  // Another host came up (or announced a changed set of agents), or is gone.
  virtual void presence(const HostPresence& presence) = 0;
  // This host was counted lost by `by_host` (cut off long enough for its will to be believed
  // there) and is back: the others do not take it back as it was; the transport joins again
  // as a new incarnation (streams to and from the old one end). Its agents are told.
  virtual void lost_to_others(const std::string& by_host) { (void)by_host; }
  // Joined again as a new incarnation after lost_to_others: its agents are there again.
  virtual void joined_again() {}
  // The registrations of `host` (up) as it announced them last.
  virtual void directory(const std::string& host, const DirectoryEntries& entries) {
    (void)host, (void)entries;
  }

 protected:
  ~TransportEvents() = default;
};

// A way between hosts (MQTT: transport/mqtt_transport.h; in one process: LocalBus).
class Transport {
 public:
  virtual ~Transport() = default;
  // Connects as `host`, announcing `agents`; events arrive at `events` until stop().
  virtual Expected<bool> start(const std::string& host, const std::vector<std::string>& agents,
                               TransportEvents& events) = 0;
  // The local agents changed (created, killed): announced again.
  virtual void announce(const std::vector<std::string>& agents) = 0;
  // This host's directory registrations changed: announced to every host (retained).
  virtual void publish_directory(const DirectoryEntries& entries) { (void)entries; }
  // Queues `envelope` for envelope.to_host: delivered exactly once while that host lives,
  // across reconnections. An error when the host is not up.
  virtual Expected<bool> send(const Envelope& envelope) = 0;
  // Waits up to `flush_ms` for what is queued to be acknowledged, announces this host
  // ended with `status`, disconnects. No event after it returns. Idempotent.
  virtual void stop(int status, int flush_ms = 2000) = 0;
};

// In-process transports joined by one bus: several runtimes in one process (tests,
// embedding). Reliable and ordered by construction; presence is immediate.
class LocalBus {
 public:
  LocalBus();
  ~LocalBus();
  LocalBus(const LocalBus&) = delete;
  LocalBus& operator=(const LocalBus&) = delete;
  // A transport on this bus (the bus must outlive it).
  std::unique_ptr<Transport> transport();
  // Makes `host` gone for the others as a dead one is (its will), without stopping it.
  void cut(const std::string& host);
  // A host cut off comes back: it is told it was lost (lost_to_others), then it is up again
  // for the others as a new incarnation (joined_again). What it sent while cut is dropped.
  void rejoin(const std::string& host);

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace teamd
