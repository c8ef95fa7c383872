// The process-wide atom table: a chunked array of names (stable addresses, lock-free
// reads by id) plus a hash map from text to id guarded by a mutex for interning.
#include "terms/atom.h"

#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace teamd {
namespace {

struct AtomEntry {
  std::string text;
  bool internal_action = false;
};

constexpr std::size_t kChunkBits = 12;
constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;
constexpr std::size_t kMaxChunks = 4096;  // 16 M atoms

class AtomTable {
 public:
  AtomTable() {
    static constexpr std::array<std::string_view, 16> fixed = {
        "[]",   "true",   "false",  "source",  "self",      "percept",  "_",         "url",
        "atomic", "error", "error_msg", "code", "code_src", "code_line", "kqml", "count"};
    for (auto name : fixed) intern(name);
  }

  AtomId intern(std::string_view name) {
    std::lock_guard lock(mutex_);
    if (auto it = ids_.find(name); it != ids_.end()) return it->second;
    const auto id = static_cast<AtomId>(size_.load(std::memory_order_relaxed));
    const std::size_t chunk = id >> kChunkBits;
    if (chunk >= kMaxChunks) throw std::length_error("atom table full");
    if (!chunks_[chunk]) chunks_[chunk] = std::make_unique<AtomEntry[]>(kChunkSize);
    AtomEntry& entry = chunks_[chunk][id & (kChunkSize - 1)];
    entry.text = std::string(name);
    entry.internal_action = !name.empty() && name.find('.') != std::string_view::npos;
    ids_.emplace(std::string_view(entry.text), id);
    size_.store(id + 1, std::memory_order_release);
    return id;
  }

  const AtomEntry& entry(AtomId id) const {
    return chunks_[id >> kChunkBits][id & (kChunkSize - 1)];
  }

 private:
  std::mutex mutex_;
  std::unordered_map<std::string_view, AtomId> ids_;
  std::array<std::unique_ptr<AtomEntry[]>, kMaxChunks> chunks_;
  std::atomic<std::size_t> size_{0};
};

AtomTable& table() {
  static AtomTable instance;
  return instance;
}

}  // namespace

AtomId intern(std::string_view name) { return table().intern(name); }
std::string_view atom_name(AtomId id) { return table().entry(id).text; }
bool is_internal_action_name(AtomId id) { return table().entry(id).internal_action; }

}  // namespace teamd
