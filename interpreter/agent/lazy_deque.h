// A std::deque that allocates nothing until the first push: libstdc++'s deque allocates
// its map and a 512-byte node when constructed, which for 100,000 mostly idle agents with
// three queues each was about 1.7 KB per agent. Same interface subset as std::deque.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>

namespace teamd {

template <typename T>
class LazyDeque {
 public:
  using Deque = std::deque<T>;
  using iterator = typename Deque::iterator;
  using const_iterator = typename Deque::const_iterator;
  using value_type = T;

  bool empty() const { return !items_ || items_->empty(); }
  std::size_t size() const { return items_ ? items_->size() : 0; }

  void push_back(T item) { get().push_back(std::move(item)); }
  void push_front(T item) { get().push_front(std::move(item)); }
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    return get().emplace_back(std::forward<Args>(args)...);
  }
  // Callers check empty() first, as with std::deque.
  T& front() { return items_->front(); }
  const T& front() const { return items_->front(); }
  T& back() { return items_->back(); }
  const T& back() const { return items_->back(); }
  void pop_front() { items_->pop_front(); }
  void pop_back() { items_->pop_back(); }
  void clear() { items_.reset(); }

  iterator begin() { return items_ ? items_->begin() : none().begin(); }
  iterator end() { return items_ ? items_->end() : none().end(); }
  const_iterator begin() const { return items_ ? items_->cbegin() : none().cbegin(); }
  const_iterator end() const { return items_ ? items_->cend() : none().cend(); }
  iterator erase(const_iterator at) { return items_->erase(at); }
  iterator erase(const_iterator first, const_iterator last) {
    if (!items_) return end();
    return items_->erase(first, last);
  }

 private:
  Deque& get() {
    if (!items_) items_ = std::make_unique<Deque>();
    return *items_;
  }
  // The iterators of an empty queue: a shared deque that is never modified.
  static Deque& none() {
    static Deque empty;
    return empty;
  }

  std::unique_ptr<Deque> items_;
};

}  // namespace teamd
