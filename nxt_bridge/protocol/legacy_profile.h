// The legacy profile: the strings of the 2012 thesis robots, byte for byte. Rescuer -> PC
// `K;X;Y;Colour` and `end`; PC -> doctor `K;X;Y;Colour`; doctor -> PC `done`. No ids, no
// heartbeat, no pose. Pure functions, thread-safe.
#pragma once

#include <string>
#include <string_view>

#include "protocol/messages.h"
#include "wire/result.h"

namespace teamd::nxt {

// A doctor target: `2;25.5;14.7;Red`.
struct LegacyTarget {
  int key = 0;
  double x = 0, y = 0;
  std::string colour;
  bool operator==(const LegacyTarget&) const = default;
};

std::string format_legacy_target(const LegacyTarget& target);
Result<LegacyTarget> parse_legacy_target(std::string_view text);

// Robot -> PC: Found (from `K;X;Y;Colour`), SearchEnd (`end`) or LegacyDone (`done`).
Result<RobotMessage> parse_legacy_robot_message(std::string_view text);
// The rescuer's report: integer cm as the 2012 robot printed them.
std::string format_legacy_found(const Found& found);

inline constexpr std::string_view legacy_end = "end";
inline constexpr std::string_view legacy_done = "done";

}  // namespace teamd::nxt
