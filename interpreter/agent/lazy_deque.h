// The agent's event, intention and message queues: a vector read from a head index, empty
// without a heap block, keeping at most a few slots once drained (issue 18: libstdc++'s
// deque kept a map and a 512-byte node per queue, ~1.7 KB an agent that had handled one
// message). Same interface subset as std::deque; iterators are the vector's.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace teamd {

template <typename T>
class LazyDeque {
 public:
  using Items = std::vector<T>;
  using iterator = typename Items::iterator;
  using const_iterator = typename Items::const_iterator;
  using value_type = T;

  // A drained queue keeps its slots up to this size (a message or an event in flight
  // allocates nothing in the steady state); a larger block goes back to the heap.
  static constexpr std::size_t kept_bytes = 256;

  bool empty() const { return head_ == items_.size(); }
  std::size_t size() const { return items_.size() - head_; }
  // The heap slots the queue holds, live or not (for the tests).
  std::size_t capacity() const { return items_.capacity(); }

  void push_back(T item) { emplace_back(std::move(item)); }
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    // The slots before the head are moved-from: reuse them when they are half or more.
    if (items_.size() == items_.capacity() && head_ > 0 && head_ * 2 >= items_.size()) compact();
    return items_.emplace_back(std::forward<Args>(args)...);
  }
  void push_front(T item) {
    if (head_ > 0) {
      items_[--head_] = std::move(item);
    } else {
      items_.insert(items_.begin(), std::move(item));
    }
  }
  // Callers check empty() first, as with std::deque.
  T& front() { return items_[head_]; }
  const T& front() const { return items_[head_]; }
  T& back() { return items_.back(); }
  const T& back() const { return items_.back(); }
  void pop_front() {
    { [[maybe_unused]] T gone = std::move(items_[head_]); }  // its resources go now; the slot stays
    ++head_;
    if (empty()) drained();
  }
  void pop_back() {
    items_.pop_back();
    if (empty()) drained();
  }
  void clear() {
    items_.clear();
    drained();
  }

  iterator begin() { return items_.begin() + static_cast<std::ptrdiff_t>(head_); }
  iterator end() { return items_.end(); }
  const_iterator begin() const { return items_.cbegin() + static_cast<std::ptrdiff_t>(head_); }
  const_iterator end() const { return items_.cend(); }
  iterator erase(const_iterator at) { return erase(at, at + 1); }
  iterator erase(const_iterator first, const_iterator last) {
    if (first == last) return items_.begin() + (first - items_.cbegin());
    auto next = items_.erase(first, last);
    if (!empty()) return next;
    drained();
    return end();
  }

 private:
  void compact() {
    items_.erase(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  void drained() {
    items_.clear();
    head_ = 0;
    if (items_.capacity() * sizeof(T) > kept_bytes) Items().swap(items_);
  }

  Items items_;
  std::size_t head_ = 0;  // items_[0, head_) are moved-from slots
};

}  // namespace teamd
