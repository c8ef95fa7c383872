// Makes a RobotLink or LinkListener from a URL (tcp://, bt://, mem://). Includes only Asio's
// executor header; the backends stay in their .cpp files.
#pragma once

#include <teamd/clock.h>

#include <boost/asio/any_io_executor.hpp>
#include <memory>
#include <string_view>

#include "link/robot_link.h"

namespace teamd::nxt {

// `robot` names the robot in every error message of the link.
Result<std::unique_ptr<RobotLink>> make_link(const boost::asio::any_io_executor& executor,
                                             const Clock& clock, std::string_view url,
                                             std::string_view robot);

// tcp://IP:PORT (port 0 picks one) or mem://NAME. bt:// cannot be listened on: robots listen.
Result<std::unique_ptr<LinkListener>> make_listener(const boost::asio::any_io_executor& executor,
                                                    const Clock& clock, std::string_view url);

}  // namespace teamd::nxt
