// Jason's directory facilitator (the yellow pages of .df_register, .df_search,
// .df_subscribe, .df_deregister): which agents provide which services, and who wants to
// hear of new providers; across hosts, the other hosts' registrations too. Thread-safe:
// agents on any worker call it.
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace teamd {

class DirectoryFacilitator {
 public:
  // Registers `agent` for `service`; returns the subscribers of the service to tell
  // (Jason sends each provider(Agent, "Service") from the agent "df").
  std::vector<std::string> add(const std::string& agent, const std::string& service);
  void remove(const std::string& agent, const std::string& service);
  // The providers of `service` in the order Jason's hash set gives them (by String.hashCode
  // bucket, by name within one).
  std::vector<std::string> providers(const std::string& service) const;
  // Subscribes `agent` to `service`; returns the current providers to tell it about.
  std::vector<std::string> subscribe(const std::string& agent, const std::string& service);
  // A killed agent leaves the directory (Jason's delAg).
  void forget(const std::string& agent);

  // Across hosts (docs/distributed.md): this host's own registrations, what it announces;
  // `changed` is called (outside the lock) after they change.
  using Entries = std::vector<std::pair<std::string, std::string>>;  // (agent, service)
  Entries local() const;
  void on_local_change(std::function<void()> changed);
  // Another host's registrations as it announced them last (none: it is gone). Returns
  // (subscriber, provider, service) for each new one a local subscriber wants to hear of.
  std::vector<std::tuple<std::string, std::string, std::string>> set_remote(const std::string& host,
                                                                            Entries entries);

 private:
  void local_changed();
  mutable std::mutex mutex_;
  std::vector<std::pair<std::string, std::string>> providers_;    // (agent, service)
  std::vector<std::pair<std::string, std::string>> subscribers_;  // (agent, service)
  std::map<std::string, Entries> remote_;                         // host -> its providers
  std::function<void()> changed_;
};

}  // namespace teamd
