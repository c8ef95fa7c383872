// The outbound queue: order, the in-flight byte window, resends after a new link, one
// completion per id.
#include "session/outbound_queue.h"

#include <gtest/gtest.h>

namespace teamd::nxt {
namespace {

std::size_t fifty(CommandId, const Command&) { return 50; }

TEST(OutboundQueue, SendsInOrderWithinTheWindowAndMoreAfterAcks) {
  OutboundQueue q(120);
  for (CommandId id = 1; id <= 5; ++id) q.add(id, Command::simple(CommandKind::beep), {});
  auto first = q.take_sendable(fifty);
  ASSERT_EQ(first.size(), 2u);  // 100 of 120 bytes
  EXPECT_EQ(first[0].id, 1u);
  EXPECT_EQ(first[1].id, 2u);
  EXPECT_TRUE(q.take_sendable(fifty).empty());
  q.on_ack(1);
  auto more = q.take_sendable(fifty);
  ASSERT_EQ(more.size(), 1u);
  EXPECT_EQ(more[0].id, 3u);
  EXPECT_EQ(q.in_flight_bytes(), 100u);
}

TEST(OutboundQueue, AnOversizeCommandStillGoesWhenNothingIsInFlight) {
  OutboundQueue q(10);
  q.add(1, Command::simple(CommandKind::beep), {});
  EXPECT_EQ(q.take_sendable(fifty).size(), 1u);
}

TEST(OutboundQueue, ANewLinkResendsEverythingOutstandingAndCompletionIsOnce) {
  OutboundQueue q(1000);
  int done = 0;
  for (CommandId id = 1; id <= 3; ++id) {
    q.add(id, Command::simple(CommandKind::beep), [&](const CommandOutcome&) { ++done; });
  }
  EXPECT_EQ(q.take_sendable(fifty).size(), 3u);
  q.on_ack(1);
  auto c = q.complete(2, true, "");
  ASSERT_TRUE(c);
  c->handler(c->outcome);
  EXPECT_FALSE(q.complete(2, true, "")) << "a duplicate DONE completes nothing";
  q.new_link();
  auto again = q.take_sendable(fifty);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0].id, 1u);
  EXPECT_EQ(again[1].id, 3u);
  EXPECT_EQ(q.resends(), 2u);
  auto restarted = q.fail_acknowledged("robot restarted");
  ASSERT_EQ(restarted.size(), 1u);
  EXPECT_EQ(restarted[0].outcome.id, 1u);
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(done, 1);
}

TEST(OutboundQueue, LegacyKeepsSentCommandsSentAndFindsTheOldestGoto) {
  OutboundQueue q(1000);
  q.keep_sent_across_links(true);
  q.add(1, Command::go_to(1, 2), {});
  q.add(2, Command::attend(5), {});
  q.add(3, Command::go_to(3, 4), {});
  EXPECT_EQ(q.take_sendable(fifty).size(), 3u);
  q.new_link();
  EXPECT_TRUE(q.take_sendable(fifty).empty());
  EXPECT_EQ(q.oldest_sent(CommandKind::go_to), 1u);
  (void)q.complete(1, true, "");
  EXPECT_EQ(q.oldest_sent(CommandKind::go_to), 3u);
}

}  // namespace
}  // namespace teamd::nxt
