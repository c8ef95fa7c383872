// The tcp:// backend: client links (the bridge to a fake NXT or a serial-to-TCP bridge) and
// a listener (the fake NXT's side). Pulls in Asio's TCP: include from .cpp files only.
#pragma once

#include <teamd/clock.h>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <memory>
#include <string>

#include "link/link_address.h"
#include "link/robot_link.h"

namespace teamd::nxt {

// The one place TCP errors become messages: "robot NAME (URL): OP: cause".
Error tcp_error(std::string_view robot, std::string_view url, const char* op,
                const boost::system::error_code& ec);

std::unique_ptr<RobotLink> make_tcp_link(const boost::asio::any_io_executor& executor,
                                         const Clock& clock, const LinkAddress& address,
                                         std::string robot);

// An accepted socket as a connected link.
std::unique_ptr<RobotLink> adopt_tcp_socket(boost::asio::ip::tcp::socket socket, const Clock& clock,
                                            std::string url);

// Listens on address.host:address.port (port 0 picks one; url() tells which).
Result<std::unique_ptr<LinkListener>> make_tcp_listener(
    const boost::asio::any_io_executor& executor, const Clock& clock, const LinkAddress& address);

}  // namespace teamd::nxt
