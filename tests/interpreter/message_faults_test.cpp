// The fault-injecting message layer: parsing --faults and what it does to messages.
#include "mas/message_faults.h"

#include <gtest/gtest.h>

namespace teamd {
namespace {

TEST(MessageFaults, ParsesEveryPart) {
  auto o = parse_message_faults("delay=5-50,reorder=0.2,dup=0.1,drop=0.01,seed=7");
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_TRUE(o->enabled);
  EXPECT_EQ(o->delay_min_ms, 5);
  EXPECT_EQ(o->delay_max_ms, 50);
  EXPECT_EQ(o->reorder, 0.2);
  EXPECT_EQ(o->duplicate, 0.1);
  EXPECT_EQ(o->drop, 0.01);
  EXPECT_EQ(o->seed, 7u);
  auto d = parse_message_faults("delay=30");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->delay_min_ms, 0);
  EXPECT_EQ(d->delay_max_ms, 30);
}

TEST(MessageFaults, RejectsBadSpecs) {
  EXPECT_FALSE(parse_message_faults("delay=50-5").ok());
  EXPECT_FALSE(parse_message_faults("drop=2").ok());
  EXPECT_FALSE(parse_message_faults("loose=0.1").ok());
  EXPECT_FALSE(parse_message_faults("dup").ok());
}

TEST(MessageFaults, DelaysDuplicatesAndDropsAtTheGivenRates) {
  auto o = parse_message_faults("delay=10-20,dup=0.25,drop=0.1,seed=3");
  ASSERT_TRUE(o.ok());
  MessageFaults faults(*o);
  Message m;
  int copies = 0, dropped = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto d = faults.deliveries(m);
    if (d.empty()) ++dropped;
    copies += static_cast<int>(d.size());
    for (double ms : d) {
      EXPECT_GE(ms, 10);
      EXPECT_LE(ms, 20);
    }
  }
  EXPECT_NEAR(dropped, 400, 80);
  EXPECT_NEAR(copies, 3600 * 1.25, 150);
  EXPECT_EQ(faults.counts().messages, 4000u);
  EXPECT_EQ(faults.counts().dropped, static_cast<std::uint64_t>(dropped));
}

TEST(MessageFaults, ASeedGivesTheSameFaults) {
  auto o = parse_message_faults("delay=0-50,reorder=0.3,dup=0.3,seed=11");
  MessageFaults a(*o), b(*o);
  Message m;
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.deliveries(m), b.deliveries(m));
}

}  // namespace
}  // namespace teamd
