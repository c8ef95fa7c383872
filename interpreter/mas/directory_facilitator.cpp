// The directory facilitator's tables: (agent, service) pairs, kept without duplicates.
#include "mas/directory_facilitator.h"

#include <algorithm>
#include <cstdint>

namespace teamd {

namespace {

// Jason's dfSearch answers a java.util.HashSet<String>: it iterates by bucket of
// String.hashCode (spread as HashMap does, the table doubling from 16 when three-quarters
// full). Within a bucket Jason's order is that of insertion, which follows its DF agent's
// belief base and so the agents' start-up race; teamd orders them by name, which is what
// Jason's runs of its cnp examples show (p2 before pr, company_A2 before company_B3).
void df_java_hash_set_order(std::vector<std::string>& names) {
  std::size_t capacity = 16;
  while (names.size() > capacity * 3 / 4) capacity *= 2;
  auto bucket = [capacity](const std::string& name) {
    std::uint32_t h = 0;
    for (const unsigned char c : name) h = 31 * h + c;  // agent names are ASCII
    return (h ^ (h >> 16)) & (capacity - 1);
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    const auto ba = bucket(a), bb = bucket(b);
    return ba != bb ? ba < bb : a < b;
  });
}

}  // namespace

std::vector<std::string> DirectoryFacilitator::add(const std::string& agent,
                                                   const std::string& service) {
  std::unique_lock lock(mutex_);
  const std::pair<std::string, std::string> entry{agent, service};
  if (std::find(providers_.begin(), providers_.end(), entry) == providers_.end())
    providers_.push_back(entry);
  std::vector<std::string> to_tell;
  for (const auto& [subscriber, wanted] : subscribers_)
    if (wanted == service) to_tell.push_back(subscriber);
  lock.unlock();
  local_changed();
  return to_tell;
}

void DirectoryFacilitator::remove(const std::string& agent, const std::string& service) {
  {
    std::lock_guard lock(mutex_);
    const std::pair<std::string, std::string> entry{agent, service};
    providers_.erase(std::remove(providers_.begin(), providers_.end(), entry), providers_.end());
  }
  local_changed();
}

std::vector<std::string> DirectoryFacilitator::providers(const std::string& service) const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [agent, offered] : providers_)
    if (offered == service) out.push_back(agent);
  for (const auto& [host, entries] : remote_)
    for (const auto& [agent, offered] : entries)
      if (offered == service && std::find(out.begin(), out.end(), agent) == out.end())
        out.push_back(agent);
  df_java_hash_set_order(out);
  return out;
}

std::vector<std::string> DirectoryFacilitator::subscribe(const std::string& agent,
                                                         const std::string& service) {
  std::lock_guard lock(mutex_);
  const std::pair<std::string, std::string> entry{agent, service};
  if (std::find(subscribers_.begin(), subscribers_.end(), entry) == subscribers_.end())
    subscribers_.push_back(entry);
  std::vector<std::string> out;
  for (const auto& [provider, offered] : providers_)
    if (offered == service) out.push_back(provider);
  for (const auto& [host, entries] : remote_)
    for (const auto& [provider, offered] : entries)
      if (offered == service && std::find(out.begin(), out.end(), provider) == out.end())
        out.push_back(provider);
  df_java_hash_set_order(out);  // Jason tells them in its dfSearch order
  return out;
}

void DirectoryFacilitator::forget(const std::string& agent) {
  {
    std::lock_guard lock(mutex_);
    auto of = [&](const std::pair<std::string, std::string>& e) { return e.first == agent; };
    providers_.erase(std::remove_if(providers_.begin(), providers_.end(), of), providers_.end());
    subscribers_.erase(std::remove_if(subscribers_.begin(), subscribers_.end(), of),
                       subscribers_.end());
  }
  local_changed();
}

DirectoryFacilitator::Entries DirectoryFacilitator::local() const {
  std::lock_guard lock(mutex_);
  return providers_;
}

void DirectoryFacilitator::on_local_change(std::function<void()> changed) {
  std::lock_guard lock(mutex_);
  changed_ = std::move(changed);
}

void DirectoryFacilitator::local_changed() {
  std::function<void()> changed;
  {
    std::lock_guard lock(mutex_);
    changed = changed_;
  }
  if (changed) changed();
}

std::vector<std::tuple<std::string, std::string, std::string>> DirectoryFacilitator::set_remote(
    const std::string& host, Entries entries) {
  std::lock_guard lock(mutex_);
  Entries& known = remote_[host];
  std::vector<std::tuple<std::string, std::string, std::string>> to_tell;
  for (const auto& entry : entries) {
    if (std::find(known.begin(), known.end(), entry) != known.end()) continue;
    for (const auto& [subscriber, wanted] : subscribers_)
      if (wanted == entry.second) to_tell.emplace_back(subscriber, entry.first, entry.second);
  }
  if (entries.empty())
    remote_.erase(host);
  else
    known = std::move(entries);
  return to_tell;
}

}  // namespace teamd
