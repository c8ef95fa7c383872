// The Scheduler on real threads: every pushed item runs exactly once, a ring of items
// guarded like agents never runs one item on two threads, idle workers steal (and rescue a
// lone item from a worker stuck in one turn), quiescence is reported, one worker is FIFO,
// and the host thread runs an item itself when every worker is parked (push_from_host).
#include "mas/scheduler.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace teamd {
namespace {

// Ends a wait that would otherwise hang the suite when the behaviour under test is missing.
constexpr auto kHangGuard = std::chrono::seconds(30);

// A one-shot flag another thread waits for.
class Latch {
 public:
  void open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  bool wait() {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, kHangGuard, [&] { return open_; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
};

// The host's loop (the runtime's io_context): callbacks posted to it run where run_one() is called.
class HostLoop {
 public:
  void post(std::function<void()> callback) {
    std::lock_guard lock(mutex_);
    callbacks_.push_back(std::move(callback));
    changed_.notify_all();
  }
  // Runs the oldest posted callback on the calling thread; false if none came.
  bool run_one() {
    std::function<void()> next;
    {
      std::unique_lock lock(mutex_);
      if (!changed_.wait_for(lock, kHangGuard, [&] { return !callbacks_.empty(); })) return false;
      next = std::move(callbacks_.front());
      callbacks_.pop_front();
    }
    next();
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> callbacks_;
};

template <class Item>
bool every_worker_parks(Scheduler<Item>& scheduler) {
  const auto give_up = std::chrono::steady_clock::now() + kHangGuard;
  while (!scheduler.quiescent())
    if (std::chrono::steady_clock::now() > give_up)
      return false;
    else
      std::this_thread::yield();
  return true;
}

TEST(Scheduler, EveryItemPushedFromAnyThreadRunsExactlyOnce) {
  constexpr int kOutside = 4000,
                kInside = 4000;  // pushed by two foreign threads, then by the turns
  std::vector<std::atomic<int>> runs(kOutside + kInside);
  Scheduler<int>* self = nullptr;
  std::atomic<int> done{0};
  Scheduler<int> scheduler(
      2,
      [&](int item) {
        runs[item].fetch_add(1);
        if (item < kInside) self->push(kOutside + item);  // from a worker: its own queue
        done.fetch_add(1);
      },
      [&] {
        if (done.load() == kOutside + kInside) self->stop();
      });
  self = &scheduler;
  scheduler.start();
  std::thread a([&] {
    for (int i = 0; i < kOutside; i += 2) scheduler.push(i);
  });
  std::thread b([&] {
    for (int i = 1; i < kOutside; i += 2) scheduler.push(i);
  });
  a.join();
  b.join();
  scheduler.join();
  for (int i = 0; i < kOutside + kInside; ++i) ASSERT_EQ(runs[i].load(), 1) << "item " << i;
  std::uint64_t turns = 0;
  for (const auto& s : scheduler.stats()) turns += s.turns;
  EXPECT_EQ(turns, static_cast<std::uint64_t>(kOutside + kInside));
}

// Like an agent: an inbox of tokens and a scheduled flag, released as the runtime does.
struct Node {
  std::mutex inbox_mutex;
  std::vector<int> inbox;
  std::atomic<int> pending{0};
  std::atomic<bool> scheduled{false};
  std::atomic<int> running{0};
  Node* next = nullptr;
};

TEST(Scheduler, ATokenRingOnTwoWorkersDeliversEveryTokenOnceAndNeverRunsANodeTwiceAtOnce) {
  constexpr int kNodes = 64, kTokens = 16, kHops = 3000;
  std::array<Node, kNodes> nodes;
  for (int i = 0; i < kNodes; ++i) nodes[i].next = &nodes[(i + 1) % kNodes];
  std::atomic<int> arrived{0}, hops{0}, overlaps{0};
  Scheduler<Node*>* self = nullptr;
  auto post = [&](Node& node, int token) {
    {
      std::lock_guard lock(node.inbox_mutex);
      node.inbox.push_back(token);
      node.pending.fetch_add(1, std::memory_order_release);
    }
    if (!node.scheduled.exchange(true, std::memory_order_acq_rel)) self->push(&node);
  };
  Scheduler<Node*> scheduler(
      2,
      [&](Node* node) {
        if (node->running.fetch_add(1) != 0) overlaps.fetch_add(1);
        std::vector<int> tokens;
        {
          std::lock_guard lock(node->inbox_mutex);
          tokens.swap(node->inbox);
          node->pending.store(0, std::memory_order_release);
        }
        for (int token : tokens) {
          hops.fetch_add(1);
          if (token == 0)
            arrived.fetch_add(1);
          else
            post(*node->next, token - 1);
        }
        node->running.fetch_sub(1);
        node->scheduled.exchange(false, std::memory_order_acq_rel);
        if (node->pending.load(std::memory_order_acquire) > 0 &&
            !node->scheduled.exchange(true, std::memory_order_acq_rel))
          self->push(node);
      },
      [&] {
        if (arrived.load() == kTokens) self->stop();
      });
  self = &scheduler;
  for (int t = 0; t < kTokens; ++t) post(nodes[t * (kNodes / kTokens)], kHops);
  scheduler.start();
  scheduler.join();
  EXPECT_EQ(arrived.load(), kTokens);
  EXPECT_EQ(hops.load(), kTokens * (kHops + 1));
  EXPECT_EQ(overlaps.load(), 0);
}

TEST(Scheduler, AnIdleWorkerStealsFromTheQueueOfAWorkerBusyInALongTurn) {
  // The first item, on worker A, queues ten on A's own queue and then waits for one of
  // them to run: only worker B stealing can run it.
  Scheduler<int>* self = nullptr;
  Latch stolen_one_ran;
  std::atomic<int> first_worker{-1}, other_worker{-1};
  std::atomic<bool> waited{false};
  std::atomic<int> ran{0};
  Scheduler<int> scheduler(
      2,
      [&](int item) {
        ran.fetch_add(1);
        if (item == 0) {
          first_worker = self->current_worker();
          for (int i = 1; i <= 10; ++i) self->push(i);
          waited = stolen_one_ran.wait();
        } else if (self->current_worker() != first_worker.load()) {
          other_worker = self->current_worker();
          stolen_one_ran.open();
        }
      },
      [&] {
        if (ran.load() == 11) self->stop();
      });
  self = &scheduler;
  scheduler.push(0);
  scheduler.start();
  scheduler.join();
  EXPECT_TRUE(waited.load()) << "no item ran on the other worker while the first turn lasted";
  EXPECT_NE(other_worker.load(), -1);
  const auto stats = scheduler.stats();
  EXPECT_GE(stats[other_worker.load()].steals, 1u);
}

TEST(Scheduler, ALoneItemBehindAWorkerStuckInOneTurnIsRescuedByTheIdleWorker) {
  Scheduler<int>* self = nullptr;
  Latch second_ran;
  std::atomic<bool> waited{false};
  std::atomic<int> ran{0}, first_worker{-1}, second_worker{-1};
  Scheduler<int> scheduler(
      2,
      [&](int item) {
        ran.fetch_add(1);
        if (item == 0) {
          first_worker = self->current_worker();
          self->push(1);  // alone in this worker's queue: not worth waking anyone for
          waited = second_ran.wait();
        } else {
          second_worker = self->current_worker();
          second_ran.open();
        }
      },
      [&] {
        if (ran.load() == 2) self->stop();
      });
  self = &scheduler;
  scheduler.push(0);
  scheduler.start();
  scheduler.join();
  EXPECT_TRUE(waited.load());
  ASSERT_NE(second_worker.load(), -1);
  EXPECT_NE(second_worker.load(), first_worker.load());
  EXPECT_EQ(scheduler.stats()[second_worker.load()].rescues, 1u);
}

TEST(Scheduler, QuiescenceIsReportedOnceAllWorkOnTwoWorkersIsDone) {
  // A binary tree of items, each pushing its two children: quiescence only at the end.
  constexpr int kDepth = 12;
  Scheduler<int>* self = nullptr;
  std::atomic<int> ran{0}, early{0};
  Scheduler<int> scheduler(
      2,
      [&](int depth) {
        ran.fetch_add(1);
        if (depth < kDepth) {
          self->push(depth + 1);
          self->push(depth + 1);
        }
      },
      [&] {
        if (ran.load() != (2 << kDepth) - 1) early.fetch_add(1);
        self->stop();
      });
  self = &scheduler;
  scheduler.push(0);
  scheduler.start();
  scheduler.join();
  EXPECT_EQ(ran.load(), (2 << kDepth) - 1);
  EXPECT_EQ(early.load(), 0);
}

TEST(Scheduler, OneWorkerRunsItemsInTheOrderTheyWerePushed) {
  Scheduler<int>* self = nullptr;
  std::vector<int> order;
  Scheduler<int> scheduler(
      1,
      [&](int item) {
        order.push_back(item);
        if (item == 1) {
          self->push(6);
          self->push(7);
        }
      },
      [&] { self->stop(); });
  self = &scheduler;
  for (int i = 1; i <= 5; ++i) scheduler.push(i);
  scheduler.start();
  scheduler.join();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(Scheduler, AnItemPushedByTheQuiescenceCallbackRuns) {
  for (unsigned workers : {1u, 2u}) {
    Scheduler<int>* self = nullptr;
    std::atomic<int> ran{0}, phase{0};
    Scheduler<int> scheduler(
        workers, [&](int) { ran.fetch_add(1); },
        [&] {
          if (phase.fetch_add(1) == 0)
            self->push(2);  // from the worker that parked last
          else
            self->stop();
        });
    self = &scheduler;
    scheduler.push(1);
    scheduler.start();
    scheduler.join();
    EXPECT_EQ(ran.load(), 2) << workers << " workers";
  }
}

TEST(Scheduler, StopEndsWorkersThatAreAsleep) {
  Scheduler<int> scheduler(
      2, [](int) {}, [] {});
  scheduler.start();
  scheduler.push(1);
  scheduler.stop();
  scheduler.join();
  SUCCEED();  // join() returned: both workers, asleep or not, ended
}

TEST(Scheduler,
     WithEveryWorkerParkedAnItemPushedFromTheHostRunsOnTheHostWhichThenReportsQuiescence) {
  for (unsigned workers : {1u, 2u}) {
    HostLoop host;
    std::mutex mutex;
    std::thread::id ran_on, last_report_on;
    Scheduler<int> scheduler(
        workers,
        [&](int) {
          std::lock_guard lock(mutex);
          ran_on = std::this_thread::get_id();
        },
        [&] {
          std::lock_guard lock(mutex);
          last_report_on = std::this_thread::get_id();
        },
        [&](std::function<void()> callback) { host.post(std::move(callback)); });
    scheduler.start();
    ASSERT_TRUE(every_worker_parks(scheduler));
    scheduler.push_from_host(1);
    EXPECT_FALSE(scheduler.quiescent()) << "a worker is lent until the host has run the item";
    ASSERT_TRUE(host.run_one());
    {
      std::lock_guard lock(mutex);
      EXPECT_EQ(ran_on, std::this_thread::get_id()) << workers << " workers";
      EXPECT_EQ(last_report_on, std::this_thread::get_id())
          << "the host reports quiescence after its turn";
    }
    EXPECT_TRUE(scheduler.quiescent());
    scheduler.stop();
    scheduler.join();
    std::uint64_t host_turns = 0;
    for (const auto& s : scheduler.stats()) host_turns += s.host_turns;
    EXPECT_EQ(host_turns, 1u);
  }
}

TEST(Scheduler, OneWorkerLentToTheHostForOneTurnStillRunsItemsOneAtATimeInPushOrder) {
  HostLoop host;
  Scheduler<int>* self = nullptr;
  std::mutex mutex;
  std::vector<int> order;
  std::vector<std::thread::id> threads;
  std::atomic<int> running{0}, overlaps{0};
  Scheduler<int> scheduler(
      1,
      [&](int item) {
        if (running.fetch_add(1) != 0) overlaps.fetch_add(1);
        {
          std::lock_guard lock(mutex);
          order.push_back(item);
          threads.push_back(std::this_thread::get_id());
        }
        if (item == 1) self->push(4);  // from the host's turn: behind what is queued already
        running.fetch_sub(1);
      },
      [&] {
        std::lock_guard lock(mutex);
        if (order.size() == 4) self->stop();
      },
      [&](std::function<void()> callback) { host.post(std::move(callback)); },
      std::chrono::microseconds(0));
  self = &scheduler;
  scheduler.start();
  ASSERT_TRUE(every_worker_parks(scheduler));
  scheduler.push_from_host(1);  // the worker is lent: 2 and 3 must wait for the host's turn
  scheduler.push_from_host(2);
  std::thread([&] { scheduler.push(3); }).join();
  ASSERT_TRUE(host.run_one());
  scheduler.join();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(overlaps.load(), 0);
  ASSERT_EQ(threads.size(), 4u);
  EXPECT_EQ(threads[0], std::this_thread::get_id());
  EXPECT_NE(threads[1], std::this_thread::get_id());
}

TEST(Scheduler, WithinItsBudgetTheHostAlsoRunsWhatItsTurnQueuedInOrderThenHandsTheWorkerBack) {
  HostLoop host;
  Scheduler<int>* self = nullptr;
  std::vector<int> order;  // host thread only
  std::atomic<bool> ran_elsewhere{false};
  std::thread::id last_report_on;
  std::mutex mutex;
  const std::thread::id host_thread = std::this_thread::get_id();
  Scheduler<int> scheduler(
      1,
      [&](int item) {
        if (std::this_thread::get_id() != host_thread) {
          ran_elsewhere = true;
          return;
        }
        order.push_back(item);
        if (item == 1) {
          self->push(2);
          self->push(3);
        }
      },
      [&] {
        std::lock_guard lock(mutex);
        last_report_on = std::this_thread::get_id();
      },
      [&](std::function<void()> callback) { host.post(std::move(callback)); },
      std::chrono::hours(1));
  self = &scheduler;
  scheduler.start();
  ASSERT_TRUE(every_worker_parks(scheduler));
  scheduler.push_from_host(1);
  while (order.size() < 3) ASSERT_TRUE(host.run_one());
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  {
    std::lock_guard lock(mutex);
    EXPECT_EQ(last_report_on, host_thread)
        << "handed back after the last turn, reported by the host";
  }
  EXPECT_TRUE(scheduler.quiescent());
  scheduler.stop();
  scheduler.join();
  EXPECT_FALSE(ran_elsewhere.load());
  EXPECT_EQ(scheduler.stats()[0].host_turns, 3u);
}

TEST(Scheduler, StopEndsAWorkerLentToTheHostAndTheHostThenRunsNothing) {
  HostLoop host;
  std::atomic<int> ran{0};
  Scheduler<int> scheduler(
      1, [&](int) { ran.fetch_add(1); }, [] {},
      [&](std::function<void()> callback) { host.post(std::move(callback)); });
  scheduler.start();
  ASSERT_TRUE(every_worker_parks(scheduler));
  scheduler.push_from_host(1);
  scheduler.stop();
  scheduler.join();  // returned: the lent worker's thread ended too
  ASSERT_TRUE(host.run_one());
  EXPECT_EQ(ran.load(), 0);
}

}  // namespace
}  // namespace teamd
