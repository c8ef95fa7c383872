// Which sanitizer this test binary (and the teamd it runs, built alongside) carries, or
// whether it runs under an emulator, and how much slower that makes it: tests that run mission
// time faster than real time divide their speed-up by the slowdown, so that what they assert
// keeps the real-time margins it has in the ordinary build.
#pragma once

#include <algorithm>
#include <string>

// gcc says so with __SANITIZE_*__, clang with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define TEAMD_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TEAMD_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define TEAMD_UNDER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TEAMD_UNDER_TSAN 1
#endif
#endif

namespace teamd::testing {

#if defined(TEAMD_UNDER_TSAN)
inline constexpr double sanitizer_slowdown = 8;  // TSan: 5-15x on these suites
#elif defined(TEAMD_UNDER_ASAN)
inline constexpr double sanitizer_slowdown = 2;
#elif defined(TEAMD_UNDER_EMULATOR)
inline constexpr double sanitizer_slowdown =
    4;  // a cross build's tests under qemu-user (scripts/cross)
#else
inline constexpr double sanitizer_slowdown = 1;
#endif

// A clock speed-up (mission time per real second) scaled down for this build, at least 1.
inline double paced_speed(double speed) { return std::max(1.0, speed / sanitizer_slowdown); }

// The same as a command-line argument ("--speed" value).
inline std::string paced_speed_arg(double speed) {
  std::string text = std::to_string(paced_speed(speed));
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

}  // namespace teamd::testing
