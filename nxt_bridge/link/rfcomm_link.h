// The bt:// backend: BlueZ RFCOMM through Asio's generic stream protocol, a non-blocking
// connect with a timeout. Where the kernel has no Bluetooth, connecting fails with a clear
// error naming the robot (EAFNOSUPPORT), never a crash. Include from .cpp files only.
#pragma once

#include <teamd/clock.h>

#include <boost/asio/any_io_executor.hpp>
#include <memory>
#include <string>

#include "link/link_address.h"
#include "link/robot_link.h"

namespace teamd::nxt {

// The one place errno/BlueZ errors become messages: "robot NAME (URL): OP: cause (ERRNO)".
Error rfcomm_error(std::string_view robot, std::string_view url, const char* op, int errno_value);

// The socket is made at connect time, so each attempt reports its own cause.
std::unique_ptr<RobotLink> make_rfcomm_link(const boost::asio::any_io_executor& executor,
                                            const Clock& clock, const LinkAddress& address,
                                            std::string robot);

}  // namespace teamd::nxt
