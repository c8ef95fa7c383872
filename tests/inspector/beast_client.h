// Test clients for the inspector over real loopback: HTTP GET, and a WebSocket that reads
// JSON messages with a deadline (Boost.Beast, on an io_context of the test's own).
#pragma once

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace teamd::testing {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = boost::asio::ip::tcp;

struct HttpReply {
  int status = 0;
  std::string body, content_type;
};

inline HttpReply http_get(std::uint16_t port, const std::string& target,
                          const std::map<std::string, std::string>& headers = {}) {
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> request(http::verb::get, target, 11);
  request.set(http::field::host, "127.0.0.1");
  for (const auto& [k, v] : headers) request.set(k, v);
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(stream, buffer, response);
  return {static_cast<int>(response.result_int()), response.body(),
          std::string(response[http::field::content_type])};
}

class WsTestClient {
 public:
  // Connects and upgrades; false (with `error`) when the server refuses.
  bool connect(std::uint16_t port, const std::string& target = "/ws") {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).connect(
        tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port), ec);
    if (!ec) ws_.handshake("127.0.0.1", target, ec);
    error = ec.message();
    return !ec;
  }
  void send(const nlohmann::json& message) { ws_.write(boost::asio::buffer(message.dump())); }
  // The next message, or nothing after `seconds`.
  std::optional<nlohmann::json> read(double seconds = 5) {
    std::optional<nlohmann::json> out;
    buffer_.clear();
    ws_.async_read(buffer_, [&](beast::error_code ec, std::size_t) {
      if (!ec) out = nlohmann::json::parse(beast::buffers_to_string(buffer_.data()));
    });
    io_.restart();
    io_.run_for(std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::duration<double>(seconds)));
    if (!io_.stopped()) {  // timed out: cancel the read and let it finish
      beast::get_lowest_layer(ws_).cancel();
      io_.restart();
      io_.run();
      broken_ = true;
    }
    return out;
  }
  // Reads until a message satisfies `want` (others skipped), or the time is up.
  std::optional<nlohmann::json> read_until(const std::function<bool(const nlohmann::json&)>& want,
                                           double seconds = 10) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!broken_ && std::chrono::steady_clock::now() < end) {
      const double left =
          std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
      auto m = read(left);
      if (m && want(*m)) return m;
    }
    return std::nullopt;
  }
  tcp::socket& socket() { return beast::get_lowest_layer(ws_).socket(); }
  std::string error;

 private:
  boost::asio::io_context io_;
  websocket::stream<beast::tcp_stream> ws_{io_};
  beast::flat_buffer buffer_;
  bool broken_ = false;
};

inline std::function<bool(const nlohmann::json&)> of_type(const std::string& type) {
  return [type](const nlohmann::json& m) { return m.value("type", "") == type; };
}

}  // namespace teamd::testing
