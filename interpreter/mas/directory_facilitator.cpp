// The directory facilitator's tables: (agent, service) pairs, kept without duplicates.
#include "mas/directory_facilitator.h"

#include <algorithm>

namespace teamd {

std::vector<std::string> DirectoryFacilitator::add(const std::string& agent, const std::string& service) {
  std::lock_guard lock(mutex_);
  const std::pair<std::string, std::string> entry{agent, service};
  if (std::find(providers_.begin(), providers_.end(), entry) == providers_.end()) providers_.push_back(entry);
  std::vector<std::string> to_tell;
  for (const auto& [subscriber, wanted] : subscribers_)
    if (wanted == service) to_tell.push_back(subscriber);
  return to_tell;
}

void DirectoryFacilitator::remove(const std::string& agent, const std::string& service) {
  std::lock_guard lock(mutex_);
  const std::pair<std::string, std::string> entry{agent, service};
  providers_.erase(std::remove(providers_.begin(), providers_.end(), entry), providers_.end());
}

std::vector<std::string> DirectoryFacilitator::providers(const std::string& service) const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [agent, offered] : providers_)
    if (offered == service) out.push_back(agent);
  return out;
}

std::vector<std::string> DirectoryFacilitator::subscribe(const std::string& agent, const std::string& service) {
  std::lock_guard lock(mutex_);
  const std::pair<std::string, std::string> entry{agent, service};
  if (std::find(subscribers_.begin(), subscribers_.end(), entry) == subscribers_.end())
    subscribers_.push_back(entry);
  std::vector<std::string> out;
  for (const auto& [provider, offered] : providers_)
    if (offered == service) out.push_back(provider);
  return out;
}

void DirectoryFacilitator::forget(const std::string& agent) {
  std::lock_guard lock(mutex_);
  auto of = [&](const std::pair<std::string, std::string>& e) { return e.first == agent; };
  providers_.erase(std::remove_if(providers_.begin(), providers_.end(), of), providers_.end());
  subscribers_.erase(std::remove_if(subscribers_.begin(), subscribers_.end(), of), subscribers_.end());
}

}  // namespace teamd
