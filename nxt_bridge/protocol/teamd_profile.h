// The teamd message profile: one ASCII line per writeUTF string, a verb and space-separated
// fields (docs/nxt-protocol.md). Formatting and strict parsing for both directions, so the
// bridge, the fake NXT and the tests share one definition. Pure functions, thread-safe.
#pragma once

#include <string>
#include <string_view>

#include "protocol/messages.h"
#include "wire/result.h"

namespace teamd::nxt {

inline constexpr int teamd_protocol_version = 1;

std::string format_pc_message(const PcMessage& message);
std::string format_robot_message(const RobotMessage& message);  // LegacyDone has no teamd form

// Errors: unknown_message (no such verb) or malformed_message (bad fields), carrying the
// message's bytes.
Result<PcMessage> parse_pc_message(std::string_view text);
Result<RobotMessage> parse_robot_message(std::string_view text);

}  // namespace teamd::nxt
