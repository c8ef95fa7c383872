// One browser on the inspector's WebSocket: what it watches, and what it is owed. Each kind
// of message ("mas", "mind", "team", ...) has one slot: a newer snapshot replaces one not yet
// written (coalesced), so a slow or stuck browser costs at most one message per kind and
// never slows the agents. A mind is sent as a delta against the last one written.
// Runs on the runtime's io_context thread only, but for stats().
#pragma once

#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "inspector_server.h"
#include "json_views.h"

namespace teamd::inspector {

class WsClient : public std::enable_shared_from_this<WsClient> {
 public:
  // `on_message` gets each text the browser sends.
  WsClient(boost::asio::ip::tcp::socket socket,
           std::function<void(WsClient&, const std::string&)> on_message);
  void accept(boost::beast::http::request<boost::beast::http::string_body> request);

  // Replaces what waits under `kind` (and writes it when nothing is being written).
  void send(const std::string& kind, std::shared_ptr<const std::string> text);
  void send_mind(const std::string& agent, std::shared_ptr<const MindSections> mind);
  void close();
  bool open() const { return open_; }
  bool idle() const { return !busy_ && pending_.empty(); }  // all written
  ClientStats stats() const;

  // What it watches (the page's tab): "mas", "mind" (of `agent`), "team", "robots".
  std::string view = "mas", agent;

 private:
  struct Pending {
    std::function<std::string()> make;  // the text, made when its turn to be written comes
    std::size_t bytes = 0;
  };
  void put(const std::string& kind, Pending pending);
  void write_next();
  void read_next();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  std::function<void(WsClient&, const std::string&)> on_message_;
  boost::beast::flat_buffer in_;
  std::map<std::string, Pending> pending_;
  std::string writing_;
  bool busy_ = false, open_ = false;
  std::string last_mind_agent_;
  MindSections last_mind_;
  std::atomic<std::size_t> pending_bytes_{0}, sent_{0}, coalesced_{0};
};

}  // namespace teamd::inspector
