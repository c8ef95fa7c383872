// One worker's queue of runnable items (agents) for the Scheduler: FIFO for its owner, with
// a size other workers can read without the lock, and "steal the newer half" for idle ones.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace teamd {

template <class Item>
class RunQueue {
 public:
  // Appends `item`; returns the queue's length after it. `order` is the memory order of the
  // lock-free size that idle workers read (seq_cst when a sleeping worker must see it).
  std::size_t push(Item item, std::memory_order order = std::memory_order_relaxed) {
    std::lock_guard lock(mutex_);
    items_.push_back(std::move(item));
    size_.store(items_.size(), order);
    return items_.size();
  }

  // The oldest item, for the owner.
  std::optional<Item> pop() {
    // A foreign push this stale read misses is seen by the owner's re-check before it parks.
    if (size_.load(std::memory_order_relaxed) == 0) return std::nullopt;
    std::lock_guard lock(mutex_);
    if (items_.empty()) return std::nullopt;
    Item item = std::move(items_.front());
    items_.pop_front();
    size_.store(items_.size(), std::memory_order_relaxed);
    return item;
  }

  // For an idle worker: the newer half of the items (the owner keeps the older ones, in
  // order), or the only one when `take_single` (its owner is stuck in one long turn).
  std::vector<Item> steal(bool take_single) {
    std::vector<Item> taken;
    std::lock_guard lock(mutex_);
    std::size_t n = items_.size();
    std::size_t count = n >= 2 ? n / 2 : (n == 1 && take_single ? 1 : 0);
    taken.reserve(count);
    for (std::size_t i = n - count; i < n; ++i) taken.push_back(std::move(items_[i]));
    items_.erase(items_.end() - static_cast<std::ptrdiff_t>(count), items_.end());
    size_.store(items_.size(), std::memory_order_relaxed);
    return taken;
  }

  // Appends stolen items (in their order) to this, the thief's own queue.
  void append(std::vector<Item>& items) {
    std::lock_guard lock(mutex_);
    for (Item& item : items) items_.push_back(std::move(item));
    size_.store(items_.size(), std::memory_order_relaxed);
  }

  // Lock-free and possibly stale, except as the Scheduler orders it (see park()).
  std::size_t size(std::memory_order order = std::memory_order_relaxed) const {
    return size_.load(order);
  }

  // Turns its owner has started: an idle worker that sees the same count twice, a
  // millisecond apart, knows the owner is inside one long turn.
  std::uint64_t turns() const { return turns_.load(std::memory_order_relaxed); }
  void count_turn() {
    turns_.store(turns_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }

 private:
  // Owner and thieves touch this line; keep each worker's queue on its own.
  alignas(64) std::mutex mutex_;
  std::deque<Item> items_;
  std::atomic<std::size_t> size_{0};
  std::atomic<std::uint64_t> turns_{0};
};

}  // namespace teamd
