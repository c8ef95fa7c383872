// Jason's directory facilitator (the yellow pages of .df_register, .df_search,
// .df_subscribe, .df_deregister): which agents provide which services, and who wants to
// hear of new providers. Thread-safe: agents on any worker call it.
#pragma once

#include <mutex>
#include <string>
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

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<std::string, std::string>> providers_;    // (agent, service)
  std::vector<std::pair<std::string, std::string>> subscribers_;  // (agent, service)
};

}  // namespace teamd
