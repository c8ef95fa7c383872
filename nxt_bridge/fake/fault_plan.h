// What goes wrong on a fake NXT's link, from `--faults SPEC`: comma-separated key=value.
// Message counts are the robot's outgoing messages since it started (1-based), one-shot
// unless marked repeating. See docs/robots.md "Fault injection". Plain values.
//
//   drop_after_msgs=N   drop the link after sending N messages (once)
//   drop_after_s=T      drop the link T mission seconds after start (once)
//   drop_prob=P         each message sent or received drops the link with probability P (repeating)
//   drop_every_s=T      drop the link at random moments, on average every T mission seconds
//   (repeating) corrupt_prob=P      each message goes out with an invalid modified UTF-8 byte with
//   probability P refuse_s=T          refuse connections during the first T mission seconds
//   delay_ms=D          every outgoing write waits D mission ms (repeating)
//   stall_after_msgs=N:MS  after N messages go silent for MS mission ms (once)
//   split=N             writes leave in pieces of 1..N bytes (repeating)
//   corrupt_at=N        message N goes out with an invalid modified UTF-8 byte
//   garbage_at=N        garbage bytes go out before message N
//   oversize_at=N       a packet header of 4000 bytes (more than a robot can send) before message N
//   eos_at=N            00 00 instead of message N, then the robot closes the link
//   unknown_at=N        an unknown message ("FLY 1") before message N
//   truncate_at=N       half of message N, then the link drops
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "wire/result.h"

namespace teamd::nxt {

struct FaultPlan {
  std::size_t drop_after_msgs = 0;
  double drop_after_s = 0;
  double drop_prob = 0;
  double drop_every_s = 0;
  double corrupt_prob = 0;
  double refuse_s = 0;
  double delay_ms = 0;
  std::size_t stall_after_msgs = 0;
  double stall_ms = 0;
  std::size_t split = 0;
  std::size_t corrupt_at = 0, garbage_at = 0, oversize_at = 0, eos_at = 0, unknown_at = 0,
              truncate_at = 0;

  bool any() const;
};

Result<FaultPlan> parse_fault_plan(std::string_view spec);

}  // namespace teamd::nxt
