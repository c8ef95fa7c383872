// The runtime's multi-threaded scheduler: N worker threads, each with its own RunQueue. An item
// made runnable on a worker stays on that worker; idle workers steal; sleepers park until woken.
#pragma once

// Why not one shared queue (an io_context run by N threads): a one-token ring then hands
// every hop to the other thread through a futex. Here a worker's own pushes go to its own
// queue and wake nobody unless an item would wait behind the next one (then a sleeper is
// woken to steal the newer half). Pushes from other threads (timers, robots, signals, the
// environment) go to a sleeping worker's queue and wake exactly that worker. An idle worker
// that sees a lone item behind a worker stuck in one turn for a millisecond takes it.
// With one worker every item goes through one FIFO: the order of a --threads 1 run.
//
// Running an item on one thread at a time is the caller's business (an agent's scheduled
// flag): the Scheduler runs each pushed item once.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "mas/run_queue.h"

namespace teamd {

template <class Item>
class Scheduler {
 public:
  using RunTurn = std::function<void(Item)>;
  // Counted by each worker for itself; read them after join().
  struct Stats {
    std::uint64_t turns = 0;
    std::uint64_t steals = 0;     // steals that took at least one item
    std::uint64_t rescues = 0;    // lone items taken from a worker stuck in one turn
    std::uint64_t wakeups = 0;    // parks ended by a push (not by a timeout)
  };
  // How long a lone item may wait behind its worker's current turn before an idle worker takes it.
  static constexpr std::chrono::microseconds long_turn{1000};

  // `on_quiescent` runs (on a worker, no lock held) each time the last worker parks with
  // every queue empty; it may call stop() and push().
  Scheduler(unsigned workers, RunTurn run_turn, std::function<void()> on_quiescent)
      : run_turn_(std::move(run_turn)), on_quiescent_(std::move(on_quiescent)) {
    workers = std::max(1u, workers);
    for (unsigned i = 0; i < workers; ++i) workers_.push_back(std::make_unique<Worker>(workers));
  }
  ~Scheduler() {
    stop();
    join();
  }
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  unsigned workers() const { return static_cast<unsigned>(workers_.size()); }

  // Starts the worker threads (once). Items pushed before wait in the queues.
  void start() {
    std::lock_guard lock(park_mutex_);
    if (!threads_.empty()) return;
    for (unsigned w = 0; w < workers(); ++w) threads_.emplace_back([this, w] { work(w); });
  }

  // Any thread: `item` will run once (unless stop() comes first).
  void push(Item item) {
    if (tl_scheduler == this) {
      const std::size_t length = workers_[tl_worker]->queue.push(std::move(item));
      // The worker runs the oldest item next; one more would wait: let a sleeper steal it.
      if (length >= 2 && sleeping_.load(std::memory_order_relaxed) > 0) wake_one(tl_worker);
      return;
    }
    const unsigned target = workers() == 1 ? 0 : pick_external_target();
    // seq_cst with park()'s announcement: either that worker sees the item before it
    // sleeps, or this push sees it sleeping and wakes it.
    workers_[target]->queue.push(std::move(item), std::memory_order_seq_cst);
    if (sleeping_.load(std::memory_order_seq_cst) == 0) return;
    std::lock_guard lock(park_mutex_);
    if (workers_[target]->asleep) wake(*workers_[target]);
  }

  // Any thread: workers finish their current turn and end; queued items are dropped.
  void stop() {
    std::lock_guard lock(park_mutex_);
    stopping_.store(true, std::memory_order_release);
    for (auto& worker : workers_)
      if (worker->asleep) wake(*worker);
  }

  // Waits for the worker threads to end (after stop()). Not from a worker.
  void join() {
    std::vector<std::thread> threads;
    {
      std::lock_guard lock(park_mutex_);
      threads.swap(threads_);
    }
    for (auto& thread : threads) thread.join();
  }

  // True while every worker is parked and every queue is empty.
  bool quiescent() {
    std::lock_guard lock(park_mutex_);
    if (sleeping_.load(std::memory_order_relaxed) != workers()) return false;
    for (auto& worker : workers_)
      if (worker->queue.size(std::memory_order_seq_cst) != 0) return false;
    return true;
  }

  // The calling thread's worker index in this scheduler, or -1.
  int current_worker() const { return tl_scheduler == this ? static_cast<int>(tl_worker) : -1; }

  std::vector<Stats> stats() const {
    std::vector<Stats> out;
    for (const auto& worker : workers_) out.push_back(worker->stats);
    return out;
  }

 private:
  struct Worker {
    explicit Worker(unsigned workers) : seen_turns(workers, 0) {}
    RunQueue<Item> queue;
    // Owner only.
    Stats stats;
    std::vector<std::uint64_t> seen_turns;   // the others' turn counts when it last parked
    // Under park_mutex_.
    bool asleep = false;
    std::condition_variable wake_up;
  };

  void work(unsigned w) {
    tl_scheduler = this;
    tl_worker = w;
    Worker& me = *workers_[w];
    bool rescue = false;
    while (!stopping_.load(std::memory_order_acquire)) {
      std::optional<Item> item = me.queue.pop();
      if (!item) item = steal(w, rescue);
      if (!item) {
        rescue = park(w);
        continue;
      }
      rescue = false;
      me.queue.count_turn();
      ++me.stats.turns;
      run_turn_(std::move(*item));
    }
    tl_scheduler = nullptr;
  }

  // Runs the first stolen item's turn through the caller; the rest join the thief's queue.
  std::optional<Item> steal(unsigned w, bool rescue) {
    Worker& me = *workers_[w];
    for (unsigned k = 1; k < workers(); ++k) {
      const unsigned v = (w + k) % workers();
      Worker& victim = *workers_[v];
      const std::size_t size = victim.queue.size();
      if (size == 0) continue;
      const bool stuck = rescue && size == 1 && victim.queue.turns() == me.seen_turns[v];
      if (size < 2 && !stuck) continue;
      std::vector<Item> taken = victim.queue.steal(stuck);
      if (taken.empty()) continue;
      ++(stuck ? me.stats.rescues : me.stats.steals);
      Item first = std::move(taken.front());
      taken.erase(taken.begin());
      if (!taken.empty()) me.queue.append(taken);
      return first;
    }
    return std::nullopt;
  }

  // Sleeps until woken, stopped, or (when a lone item waits behind a busy worker) for
  // long_turn; returns true after such a timeout: the caller may then rescue that item.
  bool park(unsigned w) {
    Worker& me = *workers_[w];
    std::unique_lock lock(park_mutex_);
    if (stopping_.load(std::memory_order_relaxed)) return false;
    me.asleep = true;
    sleeping_.fetch_add(1, std::memory_order_seq_cst);
    // Announced; a foreign push from here on sees it. Re-check what came before.
    bool lone_item = false;
    for (unsigned v = 0; v < workers(); ++v) {
      const std::size_t size = workers_[v]->queue.size(std::memory_order_seq_cst);
      if (size >= 2 || (v == w && size >= 1)) {
        unpark(me);
        return false;
      }
      if (size == 1) {
        lone_item = true;
        me.seen_turns[v] = workers_[v]->queue.turns();
      }
    }
    if (!lone_item && sleeping_.load(std::memory_order_relaxed) == workers()) {
      lock.unlock();
      on_quiescent_();
      lock.lock();
      if (!me.asleep) {
        ++me.stats.wakeups;
        return false;
      }
      if (me.queue.size() != 0) {  // pushed by on_quiescent_ itself, which wakes nobody
        unpark(me);
        return false;
      }
    }
    auto woken = [&] { return !me.asleep || stopping_.load(std::memory_order_relaxed); };
    if (lone_item) {
      if (!me.wake_up.wait_for(lock, long_turn, woken)) {
        unpark(me);
        return true;
      }
    } else {
      me.wake_up.wait(lock, woken);
    }
    if (me.asleep) unpark(me);  // stopped
    else ++me.stats.wakeups;
    return false;
  }

  // Under park_mutex_.
  void unpark(Worker& worker) {
    worker.asleep = false;
    sleeping_.fetch_sub(1, std::memory_order_seq_cst);
  }
  void wake(Worker& worker) {
    unpark(worker);
    worker.wake_up.notify_one();
  }
  void wake_one(unsigned except) {
    std::lock_guard lock(park_mutex_);
    for (unsigned v = 0; v < workers(); ++v)
      if (v != except && workers_[v]->asleep) {
        wake(*workers_[v]);
        return;
      }
  }

  // A foreign push goes to a sleeping worker's queue (that worker is woken), else round robin.
  unsigned pick_external_target() {
    if (sleeping_.load(std::memory_order_relaxed) > 0) {
      std::lock_guard lock(park_mutex_);
      for (unsigned v = 0; v < workers(); ++v)
        if (workers_[v]->asleep) return v;
    }
    return next_external_.fetch_add(1, std::memory_order_relaxed) % workers();
  }

  inline static thread_local const Scheduler* tl_scheduler = nullptr;
  inline static thread_local unsigned tl_worker = 0;

  RunTurn run_turn_;
  std::function<void()> on_quiescent_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<std::thread> threads_;
  std::mutex park_mutex_;
  alignas(64) std::atomic<unsigned> sleeping_{0};   // read on every push: its own line
  std::atomic<bool> stopping_{false};
  std::atomic<unsigned> next_external_{0};
};

}  // namespace teamd
