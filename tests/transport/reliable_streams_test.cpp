// Exactly-once in-order delivery between hosts (transport/reliable_streams.h): repeats
// dropped, early ones held, acknowledged ones not sent again, a restarted host a new stream.
#ifdef TEAMD_HAVE_MQTT
#include "reliable_streams.h"

#include <gtest/gtest.h>

namespace teamd::transport {
namespace {

using Clock = std::chrono::steady_clock;

Sequenced from(const std::string& inc, std::uint64_t seq, const std::string& body) {
  return Sequenced{"a", inc, "b1", seq, body};
}

TEST(ReliableStreams, SequencedRoundTrips) {
  Sequenced s{"pi2", "17", "18", 42, std::string("x\0y", 3)};
  auto back = decode_sequenced(encode_sequenced(s));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->from_host, "pi2");
  EXPECT_EQ(back->seq, 42u);
  EXPECT_EQ(back->body, s.body);
  EXPECT_FALSE(decode_sequenced("S1:a1:b1:c1:0"));  // numbers start at 1
  EXPECT_FALSE(decode_sequenced("garbage"));
}

TEST(ReliableStreams, TheInboxDropsRepeatsAndHoldsEarlyOnes) {
  Inbox in;
  EXPECT_EQ(in.accept(from("5", 1, "one")), (std::vector<std::string>{"one"}));
  EXPECT_TRUE(in.accept(from("5", 1, "one")).empty());    // repeated
  EXPECT_TRUE(in.accept(from("5", 3, "three")).empty());  // early
  EXPECT_TRUE(in.accept(from("5", 3, "three")).empty());  // early, repeated
  EXPECT_EQ(in.accept(from("5", 2, "two")), (std::vector<std::string>{"two", "three"}));
  EXPECT_EQ(in.delivered(), 3u);
  EXPECT_EQ(in.repeats(), 2u);
}

TEST(ReliableStreams, ARestartedSenderIsANewStreamAndItsOldProcessIsIgnored) {
  Inbox in;
  in.accept(from("5", 1, "one"));
  in.accept(from("5", 2, "two"));
  EXPECT_EQ(in.accept(from("6", 1, "new one")), (std::vector<std::string>{"new one"}));
  EXPECT_TRUE(in.accept(from("5", 3, "late from the old process")).empty());
  EXPECT_EQ(in.delivered(), 1u);
}

TEST(ReliableStreams, TheOutboxKeepsWhatIsNotAcknowledgedAndSendsItAgain) {
  Outbox out;
  out.peer("b1");
  const auto t0 = Clock::now();
  out.add("a", "5", "t", "one", t0);
  out.add("a", "5", "t", "two", t0);
  out.add("a", "5", "t", "three", t0);
  EXPECT_TRUE(out.due(t0 - std::chrono::seconds(1), t0).empty());  // sent just now
  out.acknowledged("b1", 2);
  EXPECT_EQ(out.unacknowledged(), 1u);
  out.acknowledged("b0", 3);  // from another process of the receiving host: not this stream
  EXPECT_EQ(out.unacknowledged(), 1u);
  auto again = out.due(t0, t0 + std::chrono::seconds(2));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(decode_sequenced(again[0]->payload)->body, "three");
  out.peer("b2");  // the receiving host restarted: what the old one missed is gone
  EXPECT_EQ(out.unacknowledged(), 0u);
  EXPECT_EQ(decode_sequenced(out.add("a", "5", "t", "first", t0))->seq, 1u);
}

}  // namespace
}  // namespace teamd::transport
#endif
