// The mem:// backend: an in-process pair of byte streams, so a fake NXT can run inside the
// same process as the bridge (`teamd --fake-nxt`). Listeners register by name in a
// process-wide registry; connecting to a name nobody listens on is "refused". Thread-safe
// (a mutex per pipe; completions are posted to each side's executor).
#pragma once

#include <teamd/clock.h>

#include <boost/asio/any_io_executor.hpp>
#include <memory>
#include <string>
#include <utility>

#include "link/robot_link.h"

namespace teamd::nxt {

// Client side of mem://NAME.
std::unique_ptr<RobotLink> make_memory_link(const boost::asio::any_io_executor& executor,
                                            const Clock& clock, std::string name,
                                            std::string robot);

// Listens on mem://NAME; fails if the name is taken. Unregisters when destroyed or closed.
Result<std::unique_ptr<LinkListener>> make_memory_listener(
    const boost::asio::any_io_executor& executor, const Clock& clock, std::string name);

// Two connected ends (tests).
std::pair<std::unique_ptr<RobotLink>, std::unique_ptr<RobotLink>> make_memory_pair(
    const boost::asio::any_io_executor& a, const boost::asio::any_io_executor& b,
    const Clock& clock);

}  // namespace teamd::nxt
