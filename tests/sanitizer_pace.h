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

// How much slower than real time a test written for real time (speed 1: its mission-time
// margins are real-time margins) runs its mission: the slowdown, but 2 under ThreadSanitizer
// (its threads wait at full speed; the scenarios pass at half speed there, and 8 would make
// the phase 8 times longer).
#if defined(TEAMD_UNDER_TSAN)
inline constexpr double real_time_slowdown = 2;
#else
inline constexpr double real_time_slowdown = sanitizer_slowdown;
#endif

// A speed written as a command-line argument ("--speed" value): "2.5", "0.25".
inline std::string speed_arg(double speed) {
  std::string text = std::to_string(speed);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

// The same as a command-line argument ("--speed" value).
inline std::string paced_speed_arg(double speed) { return speed_arg(paced_speed(speed)); }

// The --speed of a mission written for real time: 1 in the ordinary build, 0.25 under the
// emulator (every mission time, .wait, deadline and .nano_time span, stays what the test
// says; only the real time it takes grows). And a real-time limit of such a run, scaled alike.
inline std::string real_time_speed_arg() { return speed_arg(1.0 / real_time_slowdown); }
inline int real_time_limit_ms(int ms) { return static_cast<int>(ms * real_time_slowdown); }

}  // namespace teamd::testing
