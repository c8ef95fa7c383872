// A fault-injecting RobotLink wrapper (LevelDB's fault-injection Env, for links): drops the
// link at random or after N writes, splits writes into odd-sized pieces, delays writes.
// Deterministic for a seed. Same threading as the wrapped link.
#pragma once

#include <teamd/clock.h>

#include <boost/asio/any_io_executor.hpp>
#include <cstdint>
#include <memory>

#include "link/robot_link.h"

namespace teamd::nxt {

struct LinkFaults {
  double drop_per_write = 0;          // probability that a write drops the link instead
  double drop_per_read = 0;           // probability that a completed read drops the link instead
  std::size_t drop_after_writes = 0;  // drop on write number N (0: never)
  std::size_t split_max = 0;          // write in pieces of 1..split_max bytes (0: whole)
  double delay_ms = 0;                // mission ms before each write goes out
  std::uint64_t seed = 1;
};

std::unique_ptr<RobotLink> make_faulty_link(std::unique_ptr<RobotLink> inner, LinkFaults faults,
                                            const boost::asio::any_io_executor& executor,
                                            const Clock& clock);

}  // namespace teamd::nxt
