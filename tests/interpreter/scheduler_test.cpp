// The Scheduler on real threads: every pushed item runs exactly once, a ring of items
// guarded like agents never runs one item on two threads, idle workers steal (and rescue a
// lone item from a worker stuck in one turn), quiescence is reported, one worker is FIFO.
#include "mas/scheduler.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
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

TEST(Scheduler, EveryItemPushedFromAnyThreadRunsExactlyOnce) {
  constexpr int kOutside = 4000, kInside = 4000;  // pushed by two foreign threads, then by the turns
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
  std::thread a([&] { for (int i = 0; i < kOutside; i += 2) scheduler.push(i); });
  std::thread b([&] { for (int i = 1; i < kOutside; i += 2) scheduler.push(i); });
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
          if (token == 0) arrived.fetch_add(1);
          else post(*node->next, token - 1);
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
          if (phase.fetch_add(1) == 0) self->push(2);  // from the worker that parked last
          else self->stop();
        });
    self = &scheduler;
    scheduler.push(1);
    scheduler.start();
    scheduler.join();
    EXPECT_EQ(ran.load(), 2) << workers << " workers";
  }
}

TEST(Scheduler, StopEndsWorkersThatAreAsleep) {
  Scheduler<int> scheduler(2, [](int) {}, [] {});
  scheduler.start();
  scheduler.push(1);
  scheduler.stop();
  scheduler.join();
  SUCCEED();  // join() returned: both workers, asleep or not, ended
}

}  // namespace
}  // namespace teamd
