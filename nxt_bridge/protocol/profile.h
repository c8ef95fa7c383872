// The two message profiles by name ("legacy" | "teamd") and the robot roles. Pure values.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace teamd::nxt {

enum class ProfileKind : std::uint8_t { legacy, teamd };
enum class RobotRole : std::uint8_t { rescuer, doctor };

inline std::optional<ProfileKind> parse_profile(std::string_view name) {
  if (name == "legacy") return ProfileKind::legacy;
  if (name == "teamd") return ProfileKind::teamd;
  return std::nullopt;
}
inline std::string_view profile_name(ProfileKind p) {
  return p == ProfileKind::legacy ? "legacy" : "teamd";
}
inline std::optional<RobotRole> parse_role(std::string_view name) {
  if (name == "rescuer") return RobotRole::rescuer;
  if (name == "doctor") return RobotRole::doctor;
  return std::nullopt;
}
inline std::string_view role_name(RobotRole r) {
  return r == RobotRole::rescuer ? "rescuer" : "doctor";
}

}  // namespace teamd::nxt
