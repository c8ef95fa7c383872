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
// The host thread (the one running the io_context: robots, timers) pushes through
// push_from_host(). When every worker is parked and every queue is empty, waking a worker
// would cost a futex wake there and an epoll interrupt back for the robot command the turn
// sends (benchmark 9: ~2 of those per sensor event). Instead the host borrows a parked worker
// (it stays parked, out of the sleeping count) and runs that item's turn itself, from its
// own loop once the current handler (which may hold locks) has returned. What that turn or
// the host's other handlers queue on the lent worker the host runs too, one turn per callback
// (its sockets and timers in between), for up to host_budget; then it hands the worker back,
// waking it if anything is still queued. Waking the worker for a turn's follow-up would put
// every robot event behind that wake-up, and behind the OS's delay in running the woken
// thread on a loaded machine (9 ms seen). At most one worker is lent, and its thread never
// runs while lent: a --threads 1 run still has one runner and one FIFO.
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
  // Queues a callback on the host thread's own loop (e.g. boost::asio::post to its io_context).
  using HostPost = std::function<void(std::function<void()>)>;
  // Counted by each worker for itself; read them after join().
  struct Stats {
    std::uint64_t turns = 0;
    std::uint64_t steals = 0;   // steals that took at least one item
    std::uint64_t rescues = 0;  // lone items taken from a worker stuck in one turn
    std::uint64_t wakeups = 0;  // parks ended by a push (not by a timeout)
    std::uint64_t host_turns =
        0;  // of `turns`, run by the host thread while it had the worker lent
  };
  // How long a lone item may wait behind its worker's current turn before an idle worker takes it.
  static constexpr std::chrono::microseconds long_turn{1000};
  // How long the host may keep a lent worker, running its queue, before handing it back.
  static constexpr std::chrono::microseconds default_host_budget{1000};

  // `on_quiescent` runs (on a worker, no lock held) each time the last worker parks with
  // every queue empty (or on the host, when it hands back the last worker); it may call
  // stop() and push(). Without `host_post`, push_from_host() is push().
  Scheduler(unsigned workers, RunTurn run_turn, std::function<void()> on_quiescent,
            HostPost host_post = {}, std::chrono::microseconds host_budget = default_host_budget)
      : run_turn_(std::move(run_turn)),
        on_quiescent_(std::move(on_quiescent)),
        host_post_(std::move(host_post)),
        host_budget_(host_budget) {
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

  // Only from the host thread, the one whose loop runs `host_post`'s callbacks (never from
  // inside such a callback's turn: there it is push()). Like push(), except that when every
  // worker is parked and every queue is empty the item's turn runs on the host, from its
  // loop, instead of waking a worker.
  void push_from_host(Item item) {
    if (!host_post_ || tl_scheduler == this) return push(std::move(item));
    std::unique_lock lock(park_mutex_);
    if (stopping_.load(std::memory_order_relaxed) || !all_parked_and_empty()) {
      lock.unlock();
      return push(std::move(item));
    }
    // Worker 0 is as good as any: all are parked. Out of the sleeping count, so nobody
    // reports quiescence and foreign pushes wake another worker (or wait in a queue).
    constexpr unsigned w = 0;
    Worker& worker = *workers_[w];
    worker.lent = true;
    unpark(worker);
    worker.queue.push(std::move(item), std::memory_order_seq_cst);
    lock.unlock();
    lent_at_ = std::chrono::steady_clock::now();
    host_post_([this] { run_lent(w); });
  }

  // Any thread: workers finish their current turn and end; queued items are dropped.
  void stop() {
    std::lock_guard lock(park_mutex_);
    stopping_.store(true, std::memory_order_release);
    for (auto& worker : workers_) {
      if (worker->asleep)
        wake(*worker);
      else if (worker->lent)
        worker->wake_up.notify_one();
    }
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

  // True while every worker is parked (none lent) and every queue is empty.
  bool quiescent() {
    std::lock_guard lock(park_mutex_);
    return all_parked_and_empty();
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
    std::vector<std::uint64_t> seen_turns;  // the others' turn counts when it last parked
    // Under park_mutex_.
    bool asleep = false;
    bool lent = false;  // to the host, which runs a turn as this worker; its thread stays parked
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
      if (!me.lent) {  // lent meanwhile: the host has the queue until it hands the worker back
        if (!me.asleep) {
          ++me.stats.wakeups;
          return false;
        }
        if (me.queue.size() != 0) {  // pushed by on_quiescent_ itself, which wakes nobody
          unpark(me);
          return false;
        }
      }
    }
    auto woken = [&] {
      return (!me.asleep && !me.lent) || stopping_.load(std::memory_order_relaxed);
    };
    if (lone_item && !me.lent) {
      if (!me.wake_up.wait_for(lock, long_turn, woken)) {
        if (!me.lent) {
          unpark(me);
          return true;
        }
        me.wake_up.wait(lock, woken);  // lent during the wait: no rescue, wait to be handed back
      }
    } else {
      me.wake_up.wait(lock, woken);
    }
    if (me.asleep)
      unpark(me);  // stopped
    else if (!me.lent)
      ++me.stats.wakeups;
    return false;
  }

  // On the host, from its loop: the lent worker's oldest item (first the one push_from_host()
  // queued, unless a rescuing worker took it) runs one turn here, as that worker.
  void run_lent(unsigned w) {
    Worker& me = *workers_[w];
    if (!stopping_.load(std::memory_order_acquire)) {
      if (std::optional<Item> item = me.queue.pop()) {
        tl_scheduler = this;
        tl_worker = w;
        me.queue.count_turn();
        ++me.stats.turns;
        ++me.stats.host_turns;
        run_turn_(std::move(*item));
        tl_scheduler = nullptr;
      }
      // A stale size only hands the worker back early: the check below is under the lock.
      if (me.queue.size() != 0 && std::chrono::steady_clock::now() - lent_at_ < host_budget_) {
        host_post_([this, w] { run_lent(w); });
        return;
      }
    }
    // Handed back: it wakes for what was queued meanwhile (its own FIFO, in order), else it
    // is parked again, and if it was the last, the host reports quiescence in its place.
    bool quiescent = false;
    {
      std::lock_guard lock(park_mutex_);
      me.lent = false;
      if (stopping_.load(std::memory_order_relaxed) ||
          me.queue.size(std::memory_order_seq_cst) != 0) {
        me.wake_up.notify_one();
      } else {
        me.asleep = true;
        sleeping_.fetch_add(1, std::memory_order_seq_cst);
        quiescent = all_parked_and_empty();
      }
    }
    if (quiescent) on_quiescent_();
  }

  // Under park_mutex_.
  bool all_parked_and_empty() const {
    if (sleeping_.load(std::memory_order_seq_cst) != workers()) return false;
    for (const auto& worker : workers_)
      if (worker->queue.size(std::memory_order_seq_cst) != 0) return false;
    return true;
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
  HostPost host_post_;
  std::chrono::microseconds host_budget_;
  std::chrono::steady_clock::time_point lent_at_;  // host thread only
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<std::thread> threads_;
  std::mutex park_mutex_;
  alignas(64) std::atomic<unsigned> sleeping_{0};  // read on every push: its own line
  std::atomic<bool> stopping_{false};
  std::atomic<unsigned> next_external_{0};
};

}  // namespace teamd
