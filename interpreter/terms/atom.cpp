// The process-wide atom table: a chunked array of names (stable addresses, lock-free
// reads by id) plus a hash map from text to id guarded by a mutex for interning.
#include "terms/atom.h"

#include <array>
#include <atomic>
#include <bit>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace teamd {

// Whether any "ns::name" atom was interned: until one is, no literal has a namespace and
// unification skips the check (declared where it is read, logic/unify.cpp).
std::atomic<bool> qualified_atoms_exist{false};

namespace {

struct AtomEntry {
  std::string text;
  bool internal_action = false;
  // "ns::name": the ids of ns and of name (a namespace-qualified functor, see atom.h).
  bool qualified = false;
  AtomId ns = 0;
  AtomId local = 0;
};

// Chunk k holds kFirstChunk << k entries, so a program with a few hundred atoms touches
// 10 KB at start-up (a flat 4,096-entry first chunk was 160 KB of page faults), and ids
// still map to a chunk and a slot with one bit_width.
constexpr std::size_t kFirstChunkBits = 8;
constexpr std::size_t kFirstChunk = std::size_t{1} << kFirstChunkBits;
constexpr std::size_t kMaxChunks = 16;  // 256 x (2^16 - 1): 16 M atoms

struct Slot {
  std::size_t chunk;
  std::size_t index;
};

constexpr Slot slot_of(std::size_t id) {
  const std::size_t v = id + kFirstChunk;
  const auto chunk = static_cast<std::size_t>(std::bit_width(v)) - kFirstChunkBits - 1;
  return {chunk, v - (kFirstChunk << chunk)};
}
static_assert(slot_of(0).chunk == 0 && slot_of(kFirstChunk - 1).index == kFirstChunk - 1);
static_assert(slot_of(kFirstChunk).chunk == 1 && slot_of(kFirstChunk).index == 0);

class AtomTable {
 public:
  AtomTable() {
    ids_.reserve(kFirstChunk);
    static constexpr std::array<std::string_view, 20> fixed = {
        "[]",     "true",  "false",     "source", "self",     "percept",   "_",    "url",
        "atomic", "error", "error_msg", "code",   "code_src", "code_line", "kqml", "count",
        "$avar",     // id 16: avar_functor in terms/annotated_var.h
        ":-",        // id 17: rule_functor in terms/rule_term.h
        "::",        // id 18: atoms::ns_functor
        "default"};  // id 19: atoms::default_ns
    for (auto name : fixed) intern(name);
  }

  AtomId intern(std::string_view name) {
    std::unique_lock lock(mutex_);
    if (auto it = ids_.find(name); it != ids_.end()) return it->second;
    // "ns::name" (not "::" itself, nor a quoted atom): its parts are interned first, so
    // that qualified() and the namespace views are lock-free reads.
    AtomId ns = 0, local = 0;
    bool qualified = false;
    if (const auto sep = name.find("::"); sep != std::string_view::npos && sep > 0 &&
                                          sep + 2 < name.size() && name[0] != '\'' &&
                                          name[0] != '"') {
      lock.unlock();
      ns = intern(name.substr(0, sep));
      local = intern(name.substr(sep + 2));
      qualified = true;
      qualified_atoms_exist.store(true, std::memory_order_relaxed);
      lock.lock();
      if (auto it = ids_.find(name); it != ids_.end()) return it->second;
    }
    const auto id = static_cast<AtomId>(size_.load(std::memory_order_relaxed));
    const Slot at = slot_of(id);
    if (at.chunk >= kMaxChunks) throw std::length_error("atom table full");
    if (!chunks_[at.chunk])
      chunks_[at.chunk] = std::make_unique<AtomEntry[]>(kFirstChunk << at.chunk);
    AtomEntry& entry = chunks_[at.chunk][at.index];
    entry.text = std::string(name);
    entry.internal_action = !qualified && !name.empty() && name.find('.') != std::string_view::npos;
    entry.qualified = qualified;
    entry.ns = ns;
    entry.local = local;
    ids_.emplace(std::string_view(entry.text), id);
    size_.store(id + 1, std::memory_order_release);
    return id;
  }

  const AtomEntry& entry(AtomId id) const {
    const Slot at = slot_of(id);
    return chunks_[at.chunk][at.index];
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

bool has_namespace(AtomId id) { return table().entry(id).qualified; }

AtomId namespace_of(AtomId id) {
  const AtomEntry& entry = table().entry(id);
  return entry.qualified ? entry.ns : atoms::default_ns;
}

AtomId local_name(AtomId id) {
  const AtomEntry& entry = table().entry(id);
  return entry.qualified ? entry.local : id;
}

AtomId qualified(AtomId ns, AtomId functor) {
  const AtomId local = local_name(functor);
  if (ns == atoms::default_ns) return local;
  std::string name(atom_name(ns));
  name += "::";
  name += atom_name(local);
  return intern(name);
}

}  // namespace teamd
