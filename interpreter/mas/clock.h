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
  real_clock::duration real_duration(double mission_ms) const {
    if (mission_ms < 0) mission_ms = 0;
    return std::chrono::duration_cast<real_clock::duration>(
        std::chrono::duration<double, std::milli>(mission_ms / speed_));
  }

  // The real time point at which mission time reaches `mission_ms`.
  real_clock::time_point real_deadline(double mission_ms) const {
    return start_ + real_duration(mission_ms);
  }

 private:
  double speed_;
  real_clock::time_point start_;
};

}  // namespace teamd
