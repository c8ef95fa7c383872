// tcp:// links: resolve, connect with a timeout, then the shared socket machinery.
#include "link/tcp_link.h"

#include <boost/asio/connect.hpp>

#include "link/socket_link.h"

namespace teamd::nxt {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using TcpCore = detail::SocketCore<tcp::socket>;

detail::ErrorMapper mapper(std::string robot, std::string url) {
  return [robot = std::move(robot), url = std::move(url)](const char* op,
                                                          const boost::system::error_code& ec) {
    return tcp_error(robot, url, op, ec);
  };
}

void connect(std::shared_ptr<TcpCore> core, std::string host, std::string port, std::string robot,
             std::string url, double timeout_ms, RobotLink::ConnectHandler handler) {
  auto resolver = std::make_shared<tcp::resolver>(core->socket.get_executor());
  auto timed_out = std::make_shared<bool>(false);
  core->timer.expires_after(core->clock.real_duration(timeout_ms));
  core->timer.async_wait([core, resolver, timed_out](const boost::system::error_code& ec) {
    if (ec) return;  // cancelled: the connect finished first
    *timed_out = true;
    resolver->cancel();
    boost::system::error_code ignored;
    core->socket.close(ignored);
  });
  auto fail_timeout = [robot, url, timeout_ms]() {
    return make_error(ErrorKind::timeout,
                      "robot " + robot + " (" + url + "): no connection within " +
                          std::to_string(static_cast<long>(timeout_ms)) + " ms");
  };
  resolver->async_resolve(
      host, port,
      [core, resolver, timed_out, handler = std::move(handler), fail_timeout](
          const boost::system::error_code& ec, tcp::resolver::results_type results) mutable {
        if (ec || *timed_out) {
          core->timer.cancel();
          return handler(*timed_out ? fail_timeout() : core->map("resolve", ec));
        }
        asio::async_connect(core->socket, results,
                            [core, timed_out, handler = std::move(handler), fail_timeout](
                                const boost::system::error_code& ec, const tcp::endpoint&) {
                              core->timer.cancel();
                              if (*timed_out) return handler(fail_timeout());
                              if (ec) return handler(core->map("connect", ec));
                              boost::system::error_code ignored;
                              core->socket.set_option(tcp::no_delay(true), ignored);
                              handler(ok_status());
                            });
      });
}

class TcpListener final : public LinkListener {
 public:
  TcpListener(tcp::acceptor acceptor, const Clock& clock, std::string host)
      : acceptor_(std::move(acceptor)), clock_(clock), host_(std::move(host)) {}
  ~TcpListener() override { close(); }

  void async_accept(AcceptHandler handler) override {
    // No `this` in the handler: it may run after the listener is gone (operation_aborted).
    acceptor_.async_accept([url = url(), &clock = clock_, handler = std::move(handler)](
                               const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) return handler(tcp_error("(listener)", url, "accept", ec));
      boost::system::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      auto peer = socket.remote_endpoint(ignored);
      handler(adopt_tcp_socket(
          std::move(socket), clock,
          "tcp://" + peer.address().to_string() + ":" + std::to_string(peer.port())));
    });
  }
  std::string url() const override { return "tcp://" + host_ + ":" + std::to_string(port_()); }
  void close() override {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
  }

 private:
  unsigned port_() const {
    boost::system::error_code ec;
    auto ep = acceptor_.local_endpoint(ec);
    return ec ? 0 : ep.port();
  }
  tcp::acceptor acceptor_;
  const Clock clock_;  // a copy (same timeline): async handlers may outlive the owner's clock
  std::string host_;
};

}  // namespace

Error tcp_error(std::string_view robot, std::string_view url, const char* op,
                const boost::system::error_code& ec) {
  std::string cause;
  ErrorKind kind = ErrorKind::io;
  if (ec == asio::error::connection_refused) {
    cause = "connection refused (is the robot or fake NXT listening?)";
    kind = ErrorKind::connect_failed;
  } else if (ec == asio::error::host_not_found || ec == asio::error::host_not_found_try_again) {
    cause = "unknown host";
    kind = ErrorKind::connect_failed;
  } else if (ec == asio::error::connection_reset || ec == asio::error::broken_pipe) {
    cause = "connection reset by the robot";
  } else if (ec == asio::error::timed_out) {
    cause = "timed out";
    kind = ErrorKind::timeout;
  } else if (ec == asio::error::operation_aborted) {
    cause = "cancelled";
    kind = ErrorKind::closed;
  } else {
    cause = ec.message();
    if (std::string_view(op) == "connect" || std::string_view(op) == "resolve") {
      kind = ErrorKind::connect_failed;
    }
  }
  return make_error(
      kind, "robot " + std::string(robot) + " (" + std::string(url) + "): " + op + ": " + cause);
}

std::unique_ptr<RobotLink> make_tcp_link(const asio::any_io_executor& executor, const Clock& clock,
                                         const LinkAddress& address, std::string robot) {
  const std::string url = address.url();
  auto core = std::make_shared<TcpCore>(tcp::socket(executor), clock, mapper(robot, url));
  auto connector = [host = address.host, port = std::to_string(address.port), robot, url](
                       std::shared_ptr<TcpCore> c, double timeout_ms, RobotLink::ConnectHandler h) {
    connect(std::move(c), host, port, robot, url, timeout_ms, std::move(h));
  };
  return std::make_unique<detail::SocketLink<tcp::socket>>(std::move(core), url, connector);
}

std::unique_ptr<RobotLink> adopt_tcp_socket(tcp::socket socket, const Clock& clock,
                                            std::string url) {
  auto core = std::make_shared<TcpCore>(std::move(socket), clock, mapper("(peer)", url));
  return std::make_unique<detail::SocketLink<tcp::socket>>(std::move(core), std::move(url),
                                                           nullptr);
}

Result<std::unique_ptr<LinkListener>> make_tcp_listener(const asio::any_io_executor& executor,
                                                        const Clock& clock,
                                                        const LinkAddress& address) {
  boost::system::error_code ec;
  auto ip = asio::ip::make_address(address.host, ec);
  if (ec)
    return make_error(ErrorKind::bad_address, "listen address must be numeric: " + address.host);
  tcp::acceptor acceptor(executor);
  const tcp::endpoint ep(ip, address.port);
  acceptor.open(ep.protocol(), ec);
  if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor.bind(ep, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return tcp_error("(listener)", address.url(), "listen", ec);
  return std::unique_ptr<LinkListener>(
      std::make_unique<TcpListener>(std::move(acceptor), clock, address.host));
}

}  // namespace teamd::nxt
