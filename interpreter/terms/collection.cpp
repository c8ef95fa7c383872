// Sets, queues and maps of Jason 3 (terms/collection.h).
#include "terms/collection.h"

#include <algorithm>

namespace teamd {

namespace {

std::unique_lock<std::mutex> lock_collection(std::mutex& m) {
  return std::unique_lock<std::mutex>(m);
}

}  // namespace

std::size_t Collection::size() const {
  auto lock = lock_collection(mutex_);
  switch (kind_) {
    case CollectionKind::set:
      return set_.size();
    case CollectionKind::map:
      return map_.size();
    default:
      return queue_.size();
  }
}

std::vector<Term> Collection::items() const {
  auto lock = lock_collection(mutex_);
  switch (kind_) {
    case CollectionKind::set:
      return {set_.begin(), set_.end()};
    case CollectionKind::map: {
      std::vector<Term> keys;
      keys.reserve(map_.size());
      for (const auto& [k, v] : map_) keys.push_back(k);
      return keys;
    }
    default:
      return {queue_.begin(), queue_.end()};
  }
}

std::vector<Term> Collection::values() const {
  auto lock = lock_collection(mutex_);
  std::vector<Term> values;
  values.reserve(map_.size());
  for (const auto& [k, v] : map_) values.push_back(v);
  return values;
}

std::vector<std::pair<Term, Term>> Collection::entries() const {
  auto lock = lock_collection(mutex_);
  return {map_.begin(), map_.end()};
}

bool Collection::contains(const Term& t) const {
  auto lock = lock_collection(mutex_);
  switch (kind_) {
    case CollectionKind::set:
      return set_.contains(t);
    case CollectionKind::map:
      return map_.contains(t);
    default:  // Java's Collection.contains: equals
      return std::any_of(queue_.begin(), queue_.end(),
                         [&](const Term& x) { return equal_terms(x, t); });
  }
}

// Java's PriorityQueue: sift the new element up from the end, the last one down from the
// top on removal, the smaller child first (so the array prints as Java prints it).
void Collection::sift_up(std::size_t i) {
  Term key = queue_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (compare_terms(key, queue_[parent]) >= 0) break;
    queue_[i] = queue_[parent];
    i = parent;
  }
  queue_[i] = std::move(key);
}

void Collection::sift_down(std::size_t i) {
  const std::size_t n = queue_.size();
  if (n == 0) return;
  Term key = queue_[i];
  const std::size_t half = n / 2;
  while (i < half) {
    std::size_t child = 2 * i + 1;
    if (child + 1 < n && compare_terms(queue_[child], queue_[child + 1]) > 0) ++child;
    if (compare_terms(key, queue_[child]) <= 0) break;
    queue_[i] = queue_[child];
    i = child;
  }
  queue_[i] = std::move(key);
}

void Collection::add(const Term& t) {
  auto lock = lock_collection(mutex_);
  switch (kind_) {
    case CollectionKind::set:
      set_.insert(t);
      return;
    case CollectionKind::map:
      return;
    case CollectionKind::queue:
      queue_.push_back(t);
      return;
    case CollectionKind::priority_queue:
      queue_.push_back(t);
      sift_up(queue_.size() - 1);
      return;
  }
}

void Collection::remove(const Term& t) {
  auto lock = lock_collection(mutex_);
  if (kind_ == CollectionKind::set)
    set_.erase(t);
  else if (kind_ == CollectionKind::map)
    map_.erase(t);
}

void Collection::clear() {
  auto lock = lock_collection(mutex_);
  set_.clear();
  queue_.clear();
  map_.clear();
}

void Collection::retain_only(std::span<const Term> ts) {
  auto lock = lock_collection(mutex_);
  std::erase_if(set_, [&](const Term& x) {
    return std::none_of(ts.begin(), ts.end(), [&](const Term& y) { return equal_terms(x, y); });
  });
}

void Collection::remove_all(std::span<const Term> ts) {
  auto lock = lock_collection(mutex_);
  for (const Term& t : ts) set_.erase(t);
}

std::optional<Term> Collection::head() const {
  auto lock = lock_collection(mutex_);
  if (queue_.empty()) return std::nullopt;
  return queue_.front();
}

std::optional<Term> Collection::poll() {
  auto lock = lock_collection(mutex_);
  if (queue_.empty()) return std::nullopt;
  Term first = queue_.front();
  if (kind_ == CollectionKind::priority_queue) {
    queue_.front() = queue_.back();
    queue_.pop_back();
    sift_down(0);
  } else {
    queue_.pop_front();
  }
  return first;
}

void Collection::put(const Term& key, const Term& value) {
  auto lock = lock_collection(mutex_);
  map_.insert_or_assign(key, value);
}

std::optional<Term> Collection::get(const Term& key) const {
  auto lock = lock_collection(mutex_);
  if (auto it = map_.find(key); it != map_.end()) return it->second;
  return std::nullopt;
}

std::optional<Term> Collection::take(const Term& key) {
  auto lock = lock_collection(mutex_);
  auto it = map_.find(key);
  if (it == map_.end()) return std::nullopt;
  Term value = std::move(it->second);
  map_.erase(it);
  return value;
}

Term Collection::copy() const {
  Term result = make_collection(kind_);
  Collection& target = collection_of(result);
  auto lock = lock_collection(mutex_);
  target.set_ = set_;
  target.queue_ = queue_;
  target.map_ = map_;
  return result;
}

Term make_collection(CollectionKind kind) {
  auto node = std::make_unique<ObjectNode>();
  node->collection = std::make_unique<Collection>(kind);
  // A walk visits a collection as one node (it prints and compares its contents itself).
  return Term(node.release(), TermKind::object, 1);
}

Collection& collection_of(const Term& t) { return *t.object_node().collection; }

bool collections_equal(const Term& a, const Term& b) {
  if (a.same_as(b)) return true;
  const Collection& x = collection_of(a);
  const Collection& y = collection_of(b);
  if (x.kind() != CollectionKind::set || y.kind() != CollectionKind::set) return false;
  const std::vector<Term> xs = x.items(), ys = y.items();
  return std::equal(xs.begin(), xs.end(), ys.begin(), ys.end(),
                    [](const Term& p, const Term& q) { return compare_terms(p, q) == 0; });
}

int compare_collections(const Term& a, const Term& b) {
  if (collections_equal(a, b)) return 0;
  const std::vector<Term> xs = collection_of(a).items(), ys = collection_of(b).items();
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
    if (const int c = compare_terms(xs[i], ys[i]); c != 0) return c;
  if (xs.size() != ys.size()) return xs.size() < ys.size() ? -1 : 1;
  return a.object_node().collection.get() < b.object_node().collection.get() ? -1 : 1;
}

std::string_view collection_type_name(const Term& t) {
  switch (collection_of(t).kind()) {
    case CollectionKind::set:
      return "set";
    case CollectionKind::map:
      return "map";
    default:
      return "queue";
  }
}

}  // namespace teamd
