// Both message profiles: every message kind round-trips, malformed input is an error that
// carries the offending bytes.
#include <gtest/gtest.h>

#include "protocol/legacy_profile.h"
#include "protocol/teamd_profile.h"
#include "protocol/text_fields.h"
#include "wire/message_codec.h"

namespace teamd::nxt {
namespace {

TEST(TeamdProfile, EveryPcMessageRoundTrips) {
  const std::vector<std::pair<PcMessage, std::string>> cases = {
      {PcHello{"s1a2", 1}, "HELLO s1a2 1"},
      {PcCommand{7, Command::go_to(170, 30.5)}, "CMD 7 GOTO 170 30.5"},
      {PcCommand{8, Command::simple(CommandKind::stop)}, "CMD 8 STOP"},
      {PcCommand{9, Command::simple(CommandKind::beep)}, "CMD 9 BEEP"},
      {PcCommand{10, Command::attend(8000)}, "CMD 10 ATTEND 8000"},
      {PcCommand{11, Command::simple(CommandKind::start_search)}, "CMD 11 SEARCH_START"},
      {PcCommand{12, Command::simple(CommandKind::stop_search)}, "CMD 12 SEARCH_STOP"},
      {PcCommand{13, Command::remove_sheet(2)}, "CMD 13 REMOVE 2"},
      {Ping{4}, "PING 4"},
      {Pong{5}, "PONG 5"},
      {PcHalt{}, "HALT"},  // teamd is stopping: motors off (issue 14)
  };
  for (const auto& [message, text] : cases) {
    EXPECT_EQ(format_pc_message(message), text);
    auto parsed = parse_pc_message(text);
    ASSERT_TRUE(parsed) << text << ": " << parsed.error().describe();
    EXPECT_EQ(*parsed, message) << text;
  }
}

TEST(TeamdProfile, EveryRobotMessageRoundTrips) {
  const std::vector<std::pair<RobotMessage, std::string>> cases = {
      {Hello{"Rescuer", "rescuer", 1, 42}, "HELLO Rescuer rescuer 1 42"},
      {Ack{7}, "ACK 7"},
      {Done{7}, "DONE 7"},
      {Fail{8, "stopped by STOP 9"}, "FAIL 8 stopped by STOP 9"},
      {Found{1, 57, 123, "Red"}, "FOUND 1 57 123 Red"},
      {Found{2, 25.5, 14.7, "Light gray"}, "FOUND 2 25.5 14.7 Light gray"},
      {Pose{20, 20.5, -90}, "POSE 20 20.5 -90"},
      {Obstacle{24.5}, "OBSTACLE 24.5"},
      {Bump{}, "BUMP"},
      {Battery{7800}, "BATTERY 7800"},
      {SearchEnd{}, "SEARCH_END"},
      {Ping{1}, "PING 1"},
      {Pong{1}, "PONG 1"},
      {RobotError{"unknown verb 'FOO'"}, "ERR unknown verb 'FOO'"},
  };
  for (const auto& [message, text] : cases) {
    EXPECT_EQ(format_robot_message(message), text);
    auto parsed = parse_robot_message(text);
    ASSERT_TRUE(parsed) << text << ": " << parsed.error().describe();
    EXPECT_EQ(*parsed, message) << text;
  }
}

TEST(TeamdProfile, MalformedRobotMessagesAreRejectedWithTheirBytes) {
  const std::vector<std::pair<std::string, ErrorKind>> cases = {
      {"HELLO Rescuer rescuer 1", ErrorKind::malformed_message},
      {"ACK", ErrorKind::malformed_message},
      {"ACK -1", ErrorKind::malformed_message},
      {"ACK 1 2", ErrorKind::malformed_message},
      {"ACK  1", ErrorKind::malformed_message},
      {"DONE 99999999999", ErrorKind::malformed_message},
      {"FOUND 0 1 2 Red", ErrorKind::malformed_message},
      {"FOUND 1 1 2 Purple", ErrorKind::malformed_message},
      {"FOUND 1 1e3 2 Red", ErrorKind::malformed_message},
      {"POSE 1 2", ErrorKind::malformed_message},
      {"POSE 1 2 nan", ErrorKind::malformed_message},
      {"BUMP now", ErrorKind::malformed_message},
      {"BATTERY 7.8", ErrorKind::malformed_message},
      {"done", ErrorKind::unknown_message},
      {"FLY 1", ErrorKind::unknown_message},
      {"", ErrorKind::unknown_message},
      {"ACK 1\n", ErrorKind::malformed_message},
      {"ERR ", ErrorKind::malformed_message},
  };
  for (const auto& [text, kind] : cases) {
    auto parsed = parse_robot_message(text);
    ASSERT_FALSE(parsed) << "'" << text << "'";
    EXPECT_EQ(parsed.error().kind, kind) << text;
    EXPECT_EQ(parsed.error().bytes, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
}

TEST(TeamdProfile, MalformedPcMessagesAreRejected) {
  for (std::string text : {"CMD 1", "CMD x BEEP", "CMD 1 GOTO 1", "CMD 1 BEEP 2", "CMD 1 ATTEND -5",
                           "CMD 1 FLY", "HELLO", "PING", "PING a", "hello"}) {
    EXPECT_FALSE(parse_pc_message(text)) << text;
  }
}

TEST(LegacyProfile, TheThesisStringsParse) {
  auto found = parse_legacy_robot_message("1;57;123;Red");
  ASSERT_TRUE(found);
  EXPECT_EQ(*found, (RobotMessage{Found{1, 57, 123, "Red"}}));
  EXPECT_EQ(*parse_legacy_robot_message("end"), RobotMessage{SearchEnd{}});
  EXPECT_EQ(*parse_legacy_robot_message("done"), RobotMessage{LegacyDone{}});
  EXPECT_EQ(format_legacy_found(Found{1, 57.4, 123, "Red"}), "1;57;123;Red");
  EXPECT_EQ(format_legacy_target({2, 25.5, 14.7, "Navy"}), "2;25.5;14.7;Navy");
  auto target = parse_legacy_target("2;25.5;14.7;Navy");
  ASSERT_TRUE(target);
  EXPECT_EQ(*target, (LegacyTarget{2, 25.5, 14.7, "Navy"}));
}

TEST(LegacyProfile, MalformedLegacyStringsAreRejected) {
  for (std::string text : {"1;57;123", "0;1;2;Red", "1;a;2;Red", "1;2;3;Purple", "END", "done ",
                           "1;2;3;Red;", ";;;", "DONE 1"}) {
    auto r = parse_legacy_robot_message(text);
    ASSERT_FALSE(r) << text;
    EXPECT_FALSE(r.error().bytes.empty());
  }
}

TEST(TextFields, DecimalsAreStrictAndPrintLikeTheRobots) {
  EXPECT_EQ(parse_decimal("25.5"), 25.5);
  EXPECT_EQ(parse_decimal("-3"), -3.0);
  for (auto bad : {"", "-", "1.", ".5", "+1", "1e2", "1,5", "12345678", " 1"}) {
    EXPECT_FALSE(parse_decimal(bad)) << bad;
  }
  EXPECT_EQ(format_decimal(20.0), "20");
  EXPECT_EQ(format_decimal(25.54), "25.5");
  EXPECT_EQ(format_decimal(-0.01), "0");
  EXPECT_EQ(format_decimal(14.7), "14.7");
}

TEST(ProtocolDoc, ByteExamplesAreWhatTheEncoderProduces) {
  // The table in docs/nxt-protocol.md.
  const std::vector<std::pair<std::string, std::string>> rows = {
      {format_pc_message(PcHello{"5f3a9c01", 1}),
       "12 00 00 10 48 45 4C 4C 4F 20 35 66 33 61 39 63 30 31 20 31"},
      {format_robot_message(Hello{"Rescuer", "rescuer", 1, 42}),
       "1C 00 00 1A 48 45 4C 4C 4F 20 52 65 73 63 75 65 72 20 72 65 73 63 75 65 72 20 31 20 34 32"},
      {format_pc_message(PcCommand{7, Command::go_to(170, 30.5)}),
       "15 00 00 13 43 4D 44 20 37 20 47 4F 54 4F 20 31 37 30 20 33 30 2E 35"},
      {format_pc_message(PcCommand{9, Command::attend(8000)}),
       "13 00 00 11 43 4D 44 20 39 20 41 54 54 45 4E 44 20 38 30 30 30"},
      {format_robot_message(Ack{7}), "07 00 00 05 41 43 4B 20 37"},
      {format_robot_message(Done{7}), "08 00 00 06 44 4F 4E 45 20 37"},
      {format_robot_message(Fail{8, "stopped"}),
       "10 00 00 0E 46 41 49 4C 20 38 20 73 74 6F 70 70 65 64"},
      {format_robot_message(Found{1, 57, 123, "Red"}),
       "14 00 00 12 46 4F 55 4E 44 20 31 20 35 37 20 31 32 33 20 52 65 64"},
      {format_pc_message(Ping{3}), "08 00 00 06 50 49 4E 47 20 33"},
      {format_robot_message(Pong{3}), "08 00 00 06 50 4F 4E 47 20 33"},
      {format_legacy_found(Found{1, 57, 123, "Red"}),
       "0E 00 00 0C 31 3B 35 37 3B 31 32 33 3B 52 65 64"},
      {std::string(legacy_end), "05 00 00 03 65 6E 64"},
      {std::string(legacy_done), "06 00 00 04 64 6F 6E 65"},
  };
  for (const auto& [text, hex] : rows) {
    std::vector<std::uint8_t> bytes;
    ASSERT_TRUE(encode_message(text, robot_max_payload, bytes));
    EXPECT_EQ(hex_bytes(bytes, 1000), hex) << text;
  }
}

}  // namespace
}  // namespace teamd::nxt
