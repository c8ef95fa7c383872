// Exactly-once, in-order delivery between hosts over a transport that may lose, repeat or
// reorder (MQTT QoS 1 across reconnections and broker restarts): each sending host numbers
// what it sends to each receiving host; the receiver acknowledges the highest number it
// delivered in order, drops repeats and holds early ones; the sender keeps what is not
// acknowledged and sends it again. A host restarted is a new incarnation: streams to and
// from its old one end. Not thread-safe (the transport locks).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace teamd::transport {

// The header in front of each envelope on the wire.
struct Sequenced {
  std::string from_host, from_incarnation, to_incarnation;
  std::uint64_t seq = 0;
  std::string body;
};
std::string encode_sequenced(const Sequenced& s);
std::optional<Sequenced> decode_sequenced(std::string_view bytes);

// Incarnations are decimal numbers that grow (start times): is `a` before `b`?
bool older_incarnation(std::string_view a, std::string_view b);

using SteadyTime = std::chrono::steady_clock::time_point;

// What this host sent to one other host and that host has not acknowledged yet.
class Outbox {
 public:
  struct Pending {
    std::string topic;    // where it goes (a resend goes the same way)
    std::string payload;  // the encoded Sequenced
    SteadyTime sent{};
  };
  // The receiving host's incarnation; a new one starts the stream again (what the old one
  // did not acknowledge died with it).
  void peer(const std::string& incarnation);
  const std::string& peer_incarnation() const { return peer_; }
  // Numbers `body` and keeps it until acknowledged; returns the payload to publish.
  std::string add(const std::string& from_host, const std::string& from_incarnation,
                  std::string topic, std::string body, SteadyTime now);
  void acknowledged(const std::string& peer_incarnation, std::uint64_t up_to);
  // Payloads sent before `older_than` (all of them after a reconnection), marked sent `now`.
  std::vector<const Pending*> due(SteadyTime older_than, SteadyTime now);
  std::size_t unacknowledged() const { return pending_.size(); }

 private:
  std::string peer_;
  std::uint64_t next_ = 1;
  std::map<std::uint64_t, Pending> pending_;
};

// What this host received from one other host.
class Inbox {
 public:
  // The bodies now deliverable, in order (empty for a repeat or an early one).
  std::vector<std::string> accept(const Sequenced& s);
  // The highest number delivered in order (what to acknowledge).
  std::uint64_t delivered() const { return next_ - 1; }
  std::size_t repeats() const { return repeats_; }

 private:
  std::string incarnation_;
  std::uint64_t next_ = 1;
  std::map<std::uint64_t, std::string> early_;
  std::size_t repeats_ = 0;
};

}  // namespace teamd::transport
