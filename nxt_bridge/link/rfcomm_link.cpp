// bt:// links: socket(AF_BLUETOOTH, SOCK_STREAM, BTPROTO_RFCOMM), sockaddr_rc channel N,
// connect without blocking (Asio waits for writable and reads SO_ERROR), timeout by timer.
#include "link/rfcomm_link.h"

#include <bluetooth/bluetooth.h>
#include <bluetooth/rfcomm.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/generic/stream_protocol.hpp>
#include <cerrno>
#include <cstring>

#include "link/socket_link.h"

namespace teamd::nxt {
namespace {

namespace asio = boost::asio;
using protocol = asio::generic::stream_protocol;
using RfcommCore = detail::SocketCore<protocol::socket>;

const char* errno_name(int e) {
  switch (e) {
    case EAFNOSUPPORT:
      return "EAFNOSUPPORT";
    case EPROTONOSUPPORT:
      return "EPROTONOSUPPORT";
    case EHOSTDOWN:
      return "EHOSTDOWN";
    case EHOSTUNREACH:
      return "EHOSTUNREACH";
    case ECONNREFUSED:
      return "ECONNREFUSED";
    case ECONNRESET:
      return "ECONNRESET";
    case ETIMEDOUT:
      return "ETIMEDOUT";
    case EACCES:
      return "EACCES";
    case EPERM:
      return "EPERM";
    case EBUSY:
      return "EBUSY";
    case ENODEV:
      return "ENODEV";
    case ENETDOWN:
      return "ENETDOWN";
    case EPIPE:
      return "EPIPE";
    case ENOTCONN:
      return "ENOTCONN";
    default:
      return "errno";
  }
}

void connect(std::shared_ptr<RfcommCore> core, LinkAddress address, std::string robot,
             std::string url, double timeout_ms, RobotLink::ConnectHandler handler) {
  const int fd = ::socket(AF_BLUETOOTH, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, BTPROTO_RFCOMM);
  if (fd < 0) {
    return core->post_error(std::move(handler), rfcomm_error(robot, url, "socket", errno));
  }
  boost::system::error_code ec;
  core->socket.assign(protocol(AF_BLUETOOTH, BTPROTO_RFCOMM), fd, ec);
  if (ec) {
    ::close(fd);
    return core->post_error(std::move(handler), rfcomm_error(robot, url, "assign", ec.value()));
  }
  sockaddr_rc sa{};
  sa.rc_family = AF_BLUETOOTH;
  // bdaddr_t is little-endian: "00:16:53:12:AD:91" is b = {91, AD, 12, 53, 16, 00} (str2ba).
  for (int i = 0; i < 6; ++i) sa.rc_bdaddr.b[i] = address.bt[static_cast<std::size_t>(5 - i)];
  sa.rc_channel = address.channel;
  auto timed_out = std::make_shared<bool>(false);
  core->timer.expires_after(core->clock.real_duration(timeout_ms));
  core->timer.async_wait([core, timed_out](const boost::system::error_code& e) {
    if (e) return;
    *timed_out = true;
    boost::system::error_code ignored;
    core->socket.close(ignored);
  });
  core->socket.async_connect(
      protocol::endpoint(&sa, sizeof sa, BTPROTO_RFCOMM),
      [core, timed_out, robot, url, timeout_ms,
       handler = std::move(handler)](const boost::system::error_code& e) {
        core->timer.cancel();
        if (*timed_out) {
          return handler(
              make_error(ErrorKind::timeout, "robot " + robot + " (" + url +
                                                 "): no RFCOMM connection within " +
                                                 std::to_string(static_cast<long>(timeout_ms)) +
                                                 " ms (robot off, out of range, or not waiting?)"));
        }
        if (e) return handler(rfcomm_error(robot, url, "connect", e.value()));
        handler(ok_status());
      });
}

}  // namespace

Error rfcomm_error(std::string_view robot, std::string_view url, const char* op, int e) {
  std::string cause;
  ErrorKind kind = std::string_view(op) == "read" || std::string_view(op) == "write"
                       ? ErrorKind::io
                       : ErrorKind::connect_failed;
  switch (e) {
    case EAFNOSUPPORT:
    case EPROTONOSUPPORT:
      cause =
          "Bluetooth is not available on this machine (the kernel has no AF_BLUETOOTH/RFCOMM "
          "support; load the bluetooth and rfcomm modules or use tcp:// with a fake NXT)";
      break;
    case ENODEV:
    case ENETDOWN:
      cause = "no Bluetooth adapter is up (bluetoothctl power on)";
      break;
    case EHOSTDOWN:
    case EHOSTUNREACH:
      cause = "robot not reachable: switched off, out of range, or not paired";
      break;
    case ECONNREFUSED:
      cause =
          "the robot refused: is its program running and waiting for a connection on this "
          "channel?";
      break;
    case EACCES:
    case EPERM:
      cause = "permission denied: pair the robot first (bluetoothctl, PIN 1234)";
      break;
    case EBUSY:
      cause = "the robot or adapter is busy (another connection open?)";
      break;
    case ETIMEDOUT:
      cause = "timed out";
      kind = ErrorKind::timeout;
      break;
    case ECONNRESET:
    case EPIPE:
    case ENOTCONN:
      cause = "link lost";
      kind = ErrorKind::io;
      break;
    case ECANCELED:
      cause = "cancelled";
      kind = ErrorKind::closed;
      break;
    default:
      cause = std::strerror(e);
      break;
  }
  return make_error(kind, "robot " + std::string(robot) + " (" + std::string(url) + "): " + op +
                              ": " + cause + " (" + errno_name(e) + ")");
}

std::unique_ptr<RobotLink> make_rfcomm_link(const asio::any_io_executor& executor,
                                            const Clock& clock, const LinkAddress& address,
                                            std::string robot) {
  const std::string url = address.url();
  auto map = [robot, url](const char* op, const boost::system::error_code& ec) {
    return rfcomm_error(robot, url, op, ec.value());
  };
  auto core = std::make_shared<RfcommCore>(protocol::socket(executor), clock, map);
  auto connector = [address, robot, url](std::shared_ptr<RfcommCore> c, double timeout_ms,
                                         RobotLink::ConnectHandler h) {
    connect(std::move(c), address, robot, url, timeout_ms, std::move(h));
  };
  return std::make_unique<detail::SocketLink<protocol::socket>>(std::move(core), url, connector);
}

}  // namespace teamd::nxt
