// The agent's queues (agent/lazy_deque.h): a vector read from a head index, with the
// deque operations the reasoning cycle uses (issue 18; their allocations: allocation_tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "agent/lazy_deque.h"

namespace teamd {
namespace {

// The deque operations the cycle uses keep their order: the goal-state events go to the
// front, .drop_event's remove_if and erase, the round-robin of intentions.
TEST(AgentQueue, KeepsDequeOrder) {
  LazyDeque<int> q;
  for (int i = 1; i <= 5; ++i) q.push_back(i);
  q.pop_front();
  q.pop_front();
  q.push_front(2);  // into the slot the pop left
  q.push_front(1);
  q.push_front(0);  // before the first slot
  EXPECT_EQ(std::vector<int>(q.begin(), q.end()), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  q.erase(std::remove_if(q.begin(), q.end(), [](int i) { return i % 2 == 1; }), q.end());
  EXPECT_EQ(std::vector<int>(q.begin(), q.end()), (std::vector<int>{0, 2, 4}));
  auto it = q.erase(q.begin() + 1);
  EXPECT_EQ(*it, 4);
  q.pop_back();
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.front(), 0);
  EXPECT_EQ(q.back(), 0);
  const std::size_t slots = q.capacity();
  for (int i = 1; i < 200; ++i) {  // a long round-robin: pushes at the back, pops at the front
    q.push_back(i);
    EXPECT_EQ(q.front(), i - 1);
    q.pop_front();
  }
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.front(), 199);
  EXPECT_EQ(q.capacity(), slots);  // the slots before the head were reused, not grown into
  q.erase(q.begin(), q.end());
  EXPECT_TRUE(q.empty());
}

TEST(AgentQueue, ADrainedQueueGivesALargeBlockBackAndKeepsASmallOne) {
  LazyDeque<int> q;
  EXPECT_EQ(q.capacity(), 0u);
  q.push_back(1);
  q.pop_front();
  EXPECT_EQ(q.capacity(), 1u);  // kept for the next message
  for (int i = 0; i < 1000; ++i) q.push_back(i);
  q.erase(q.begin(), q.end());
  EXPECT_EQ(q.capacity(), 0u);  // 4 KB went back
  for (int i = 0; i < 1000; ++i) q.push_back(i);
  q.clear();
  EXPECT_EQ(q.capacity(), 0u);
}

}  // namespace
}  // namespace teamd
