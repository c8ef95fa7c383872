// The agents of a MAS that run on other hosts, as this host's runtime sees them: which host
// each one is on (from the transport's presence), messages and control requests to them,
// and what arrives from them. A host gone makes its agents gone and adds member_lost(A)
// for each to every local agent (the teamwork library repairs); this host counted lost by
// another one adds member_lost(A) to each local agent A itself (it leaves its teams).
// Thread-safe.
#pragma once

#include <teamd/transport.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "agent/message.h"

namespace teamd {

class Runtime;

class RemoteAgents final : public TransportEvents {
 public:
  RemoteAgents(Runtime& runtime, Transport& transport, std::string host);
  ~RemoteAgents();
  RemoteAgents(const RemoteAgents&) = delete;
  RemoteAgents& operator=(const RemoteAgents&) = delete;

  const std::string& host() const { return host_; }
  // Connects, announcing the local agents.
  Expected<bool> start();
  // Until every host named is up (true), or `timeout_s` (0: for ever) passed (false).
  bool wait_for_hosts(const std::vector<std::string>& hosts, double timeout_s);
  // The host `agent` runs on, "" when it is no agent of a host up.
  std::string host_of(AtomId agent) const;
  Expected<bool> send(const Message& message);
  // The remote agents up, by host name then creation order.
  std::vector<std::string> names() const;
  std::vector<AtomId> atoms() const;
  bool kill(const std::string& agent, const std::string& killer);
  // teamd.create_agent_at: on another host, asynchronously (the agent appears with its presence).
  Expected<bool> create_at(const std::string& host, const std::string& name,
                           const std::string& source, const std::string& creator);
  // .stopMAS here: every other host is told to stop too (not when the stop came from one).
  void stop_others(int status, double deadline_ms, const std::string& by);
  void local_agents_changed();
  // Ends the transport (flushing), announcing `status`. Idempotent.
  void stop(int status);

  void received(const Envelope& envelope) override;
  void presence(const HostPresence& presence) override;
  void lost_to_others(const std::string& by_host) override;
  void joined_again() override;
  void directory(const std::string& host, const DirectoryEntries& entries) override;
  // This host's registrations changed (.df_register ...): announced to the others.
  void local_directory_changed(const DirectoryEntries& entries);
  // False once this is destroyed (the directory's callback may outlive it).
  std::shared_ptr<std::atomic<bool>> alive() const { return alive_; }

 private:
  Envelope addressed(Envelope::Kind kind, const std::string& to_host, std::string sender) const;
  Runtime& runtime_;
  Transport& transport_;
  const std::string host_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, std::vector<std::string>> agents_of_;  // hosts up -> their agents
  std::unordered_map<AtomId, std::string> host_of_;
  std::set<std::string> lost_;  // agents told lost (member_lost percepts added)
  std::map<std::string, DirectoryEntries> directory_of_;  // hosts -> their registrations
  std::shared_ptr<std::atomic<bool>> alive_ = std::make_shared<std::atomic<bool>>(true);
  std::vector<std::string> self_lost_;  // local agents told they were lost (lost_to_others)
  bool counted_lost_ = false;           // between lost_to_others and joined_again
  std::atomic<bool> stop_received_{false}, stopped_{false};
};

}  // namespace teamd
