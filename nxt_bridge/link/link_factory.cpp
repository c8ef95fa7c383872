// URL -> backend.
#include "link/link_factory.h"

#include "link/link_address.h"
#include "link/memory_link.h"
#include "link/rfcomm_link.h"
#include "link/tcp_link.h"

namespace teamd::nxt {

Result<std::unique_ptr<RobotLink>> make_link(const boost::asio::any_io_executor& executor,
                                             const Clock& clock, std::string_view url,
                                             std::string_view robot) {
  auto address = parse_link_address(url);
  if (!address) {
    Error e = address.error();
    e.message = "robot " + std::string(robot) + ": " + e.message;
    return e;
  }
  switch (address->scheme) {
    case LinkAddress::Scheme::tcp:
      return make_tcp_link(executor, clock, *address, std::string(robot));
    case LinkAddress::Scheme::bt:
      return make_rfcomm_link(executor, clock, *address, std::string(robot));
    case LinkAddress::Scheme::mem:
      return make_memory_link(executor, clock, address->name, std::string(robot));
  }
  return make_error(ErrorKind::bad_address, std::string(url));
}

Result<std::unique_ptr<LinkListener>> make_listener(const boost::asio::any_io_executor& executor,
                                                    const Clock& clock, std::string_view url) {
  auto address = parse_link_address(url);
  if (!address) return address.error();
  switch (address->scheme) {
    case LinkAddress::Scheme::tcp:
      return make_tcp_listener(executor, clock, *address);
    case LinkAddress::Scheme::mem:
      return make_memory_listener(executor, clock, address->name);
    case LinkAddress::Scheme::bt:
      break;
  }
  return make_error(ErrorKind::unsupported, "cannot listen on " + std::string(url) +
                                                ": the robot listens, the PC connects");
}

}  // namespace teamd::nxt
