// The one clock of a MAS: mission time in milliseconds, real or scaled by --speed, used
// by .wait, .time, timers, the NXT bridge and the fake NXT alike. Thread-safe (immutable);
// copies share the timeline, so objects with asynchronous work keep their own copy.
#pragma once

#include <chrono>

namespace teamd {

class Clock {
 public:
  using real_clock = std::chrono::steady_clock;

  // speed 1 runs in real time; speed 20 makes 1 s of mission time pass in 50 ms.
  explicit Clock(double speed = 1.0) : speed_(speed > 0 ? speed : 1.0), start_(real_clock::now()) {}

  double speed() const { return speed_; }

  // Mission milliseconds since the clock started.
  double now_ms() const {
    const std::chrono::duration<double, std::milli> real = real_clock::now() - start_;
    return real.count() * speed_;
  }

  // The real duration that `mission_ms` of mission time takes.
  // Saturates at max_real_wait: a huge (or infinite) delay waits that long instead of
  // overflowing into the past (`.wait(1e13)` returned at once); NaN counts as 0.
  real_clock::duration real_duration(double mission_ms) const {
    if (!(mission_ms > 0)) return real_clock::duration::zero();
    const double real_ms = mission_ms / speed_;
    if (!(real_ms < max_real_wait_ms))
      return std::chrono::duration_cast<real_clock::duration>(
          std::chrono::duration<double, std::milli>(max_real_wait_ms));
    return std::chrono::duration_cast<real_clock::duration>(
        std::chrono::duration<double, std::milli>(real_ms));
  }
  static constexpr double max_real_wait_ms = 100.0 * 365 * 24 * 3600 * 1000;  // 100 years

  // The real time point at which mission time reaches `mission_ms`.
  real_clock::time_point real_deadline(double mission_ms) const {
    return start_ + real_duration(mission_ms);
  }

 private:
  double speed_;
  real_clock::time_point start_;
};

}  // namespace teamd
