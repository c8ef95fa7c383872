// PACKET framing: chunking like the robot and the PC, split and joined packets, the sticky
// end of stream, oversize headers.
#include "wire/packet.h"

#include <gtest/gtest.h>

#include <random>

#include "wire/message_codec.h"

namespace teamd::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(Packet, ARobotFlushOf300BytesLeavesAs254Then46) {
  Bytes stream(300, 0x41);
  Bytes out;
  ASSERT_TRUE(append_packets(stream, robot_max_payload, out));
  ASSERT_EQ(out.size(), 304u);
  EXPECT_EQ(out[0], 0xFE);
  EXPECT_EQ(out[1], 0x00);
  EXPECT_EQ(out[256], 0x2E);
  EXPECT_EQ(out[257], 0x00);
}

TEST(Packet, ThePcSideSendsUpTo65535BytesPerPacketAndNeverAnEmptyOne) {
  Bytes out;
  ASSERT_TRUE(append_packets(Bytes(65536, 1), pc_max_payload, out));
  EXPECT_EQ(out[0], 0xFF);
  EXPECT_EQ(out[1], 0xFF);
  EXPECT_EQ(out[65537], 0x01);  // then a 1-byte packet, not LeJOS's 00 00 length bug
  EXPECT_EQ(out[65538], 0x00);
  EXPECT_EQ(out.size(), 65536u + 4);
  out.clear();
  ASSERT_TRUE(append_packets(Bytes{}, 254, out));
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(append_packets(Bytes{1}, 0, out));
  EXPECT_FALSE(append_packets(Bytes{1}, 65536, out));
}

TEST(Packet, SplitAndJoinedPacketsDecodeToTheSameMessages) {
  Bytes link;
  std::vector<std::string> sent;
  for (int i = 0; i < 50; ++i) {
    sent.push_back("message " + std::to_string(i) + std::string(i * 7, 'x'));
    ASSERT_TRUE(encode_message(sent.back(), robot_max_payload, link));
  }
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    MessageDecoder decoder(robot_max_payload);
    std::vector<std::string> got;
    for (std::size_t at = 0; at < link.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 37, link.size() - at);
      ASSERT_TRUE(decoder.feed(std::span(link).subspan(at, n), got));
      at += n;
    }
    EXPECT_EQ(got, sent);
    EXPECT_FALSE(decoder.has_pending());
  }
}

TEST(Packet, AMessageMaySpanPacketsAndAPacketMayHoldSeveralMessages) {
  // writeUTF("a1") split over two packets, then one packet carrying "end" and "done".
  const Bytes link{0x01, 0x00, 0x00, 0x03, 0x00, 0x02, 0x61, 0x31, 0x0B, 0x00, 0x00,
                   0x03, 'e',  'n',  'd',  0x00, 0x04, 'd',  'o',  'n',  'e'};
  MessageDecoder decoder;
  std::vector<std::string> got;
  ASSERT_TRUE(decoder.feed(link, got));
  EXPECT_EQ(got, (std::vector<std::string>{"a1", "end", "done"}));
}

TEST(Packet, EndOfStreamIsSticky) {
  PacketDecoder decoder;
  Bytes stream;
  ASSERT_TRUE(decoder.feed(Bytes{0x01, 0x00, 0x41, 0x00, 0x00, 0x01, 0x00, 0x42}, stream));
  EXPECT_TRUE(decoder.end_of_stream());
  EXPECT_EQ(stream, Bytes{0x41});
  EXPECT_EQ(decoder.ignored_after_end(), 3u);
  ASSERT_TRUE(decoder.feed(Bytes{0x01, 0x00, 0x43}, stream));
  EXPECT_EQ(stream, Bytes{0x41});
}

TEST(Packet, AnOversizeHeaderIsAStickyErrorWithTheBytes) {
  PacketDecoder decoder(robot_max_payload);
  Bytes stream;
  auto st = decoder.feed(Bytes{0xFF, 0x00, 0x01, 0x02}, stream);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().kind, ErrorKind::oversize_packet);
  EXPECT_EQ(st.error().bytes, (Bytes{0xFF, 0x00, 0x01, 0x02}));
  EXPECT_FALSE(decoder.feed(Bytes{0x01, 0x00, 0x41}, stream));
  PacketDecoder pc;
  EXPECT_TRUE(pc.feed(Bytes{0xFF, 0x00}, stream)) << "255 is fine for a PC-side limit";
}

TEST(Packet, AHalfHeaderOrPayloadIsPending) {
  MessageDecoder decoder;
  std::vector<std::string> got;
  ASSERT_TRUE(decoder.feed(Bytes{0x06}, got));
  EXPECT_TRUE(decoder.has_pending());
  ASSERT_TRUE(decoder.feed(Bytes{0x00, 0x00, 0x04, 'd', 'o'}, got));
  EXPECT_EQ(decoder.pending(), (Bytes{0x00, 0x04, 'd', 'o'}));
  ASSERT_TRUE(decoder.feed(Bytes{'n', 'e'}, got));
  EXPECT_EQ(got, std::vector<std::string>{"done"});
  EXPECT_FALSE(decoder.has_pending());
}

}  // namespace
}  // namespace teamd::nxt
