// Jason 3's sets, queues and maps (.set.*, .queue.*, .map.*): a collection bound to a
// variable and changed in place by those actions, the one kind of term that is not immutable.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "terms/term.h"
#include "terms/term_order.h"

namespace teamd {

// set: Java's TreeSet (sorted by Jason's order of terms, no duplicates); queue: ArrayDeque
// (first in, first out); priority_queue: PriorityBlockingQueue (a binary heap on Jason's
// order, printed in its array order); map: TreeMap (keys sorted).
enum class CollectionKind : std::uint8_t { set, queue, priority_queue, map };

struct TermLess {
  bool operator()(const Term& a, const Term& b) const { return compare_terms(a, b) < 0; }
};

// The contents, guarded by a mutex: a collection may travel in a message to another agent.
class Collection {
 public:
  explicit Collection(CollectionKind kind) : kind_(kind) {}
  CollectionKind kind() const noexcept { return kind_; }

  std::size_t size() const;
  // The elements in iteration order (a map's keys), or a map's values.
  std::vector<Term> items() const;
  std::vector<Term> values() const;
  std::vector<std::pair<Term, Term>> entries() const;
  bool contains(const Term& t) const;

  void add(const Term& t);     // set: insert; queues: offer
  void remove(const Term& t);  // set: erase
  void clear();
  void retain_only(std::span<const Term> ts);  // set intersection
  void remove_all(std::span<const Term> ts);   // set difference
  std::optional<Term> head() const;            // queues: peek
  std::optional<Term> poll();                  // queues: remove the head
  void put(const Term& key, const Term& value);
  std::optional<Term> get(const Term& key) const;
  std::optional<Term> take(const Term& key);  // map: remove the key, return its value
  // A new collection of the same kind with the same elements.
  Term copy() const;

 private:
  void sift_up(std::size_t i);
  void sift_down(std::size_t i);

  mutable std::mutex mutex_;
  CollectionKind kind_;
  std::set<Term, TermLess> set_;
  std::deque<Term> queue_;  // queue in order; priority queue as Java's heap array
  std::map<Term, Term, TermLess> map_;
};

// The node of a TermKind::object term.
struct ObjectNode : Node {
  std::unique_ptr<Collection> collection;
};

Term make_collection(CollectionKind kind);
// The collection of an object term (t.is_object()).
Collection& collection_of(const Term& t);
// Jason's equality of collections: sets by contents; queues and maps only themselves (Java's
// ArrayDeque has no equals; Jason 3.3.2's MapTermImpl.equals tests for a set and so fails).
bool collections_equal(const Term& a, const Term& b);
int compare_collections(const Term& a, const Term& b);
std::string_view collection_type_name(const Term& t);  // set, queue, map

}  // namespace teamd
