// The inspector's WebSocket client: slots per kind, writes one at a time, mind deltas.
#include "ws_client.h"

namespace teamd::inspector {

namespace beast = boost::beast;
namespace websocket = beast::websocket;

WsClient::WsClient(boost::asio::ip::tcp::socket socket,
                   std::function<void(WsClient&, const std::string&)> on_message)
    : ws_(std::move(socket)), on_message_(std::move(on_message)) {}

void WsClient::accept(beast::http::request<beast::http::string_body> request) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(64 * 1024);
  ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    self->open_ = true;
    self->read_next();
    self->write_next();
  });
}

void WsClient::read_next() {
  ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) {
      self->open_ = false;
      return;
    }
    std::string text = beast::buffers_to_string(self->in_.data());
    self->in_.consume(self->in_.size());
    self->on_message_(*self, text);
    self->read_next();
  });
}

void WsClient::put(const std::string& kind, Pending pending) {
  auto [it, added] = pending_.try_emplace(kind);
  if (!added) {
    pending_bytes_ -= it->second.bytes;
    ++coalesced_;
  }
  pending_bytes_ += pending.bytes;
  it->second = std::move(pending);
  write_next();
}

void WsClient::send(const std::string& kind, std::shared_ptr<const std::string> text) {
  const std::size_t bytes = text->size();
  put(kind, {[text] { return *text; }, bytes});
}

void WsClient::send_mind(const std::string& agent, std::shared_ptr<const MindSections> mind) {
  std::size_t bytes = 0;
  for (const auto& [name, text] : *mind) bytes += text.size();
  put("mind", {[this, agent, mind] {
                 const bool delta = agent == last_mind_agent_;
                 std::string text = R"({"type":"mind","agent":)" + nlohmann::json(agent).dump() +
                                    R"(,"delta":)" + (delta ? "true" : "false");
                 for (const auto& [name, section] : *mind) {
                   auto last = last_mind_.find(name);
                   if (delta && last != last_mind_.end() && last->second == section) continue;
                   text += ",\"" + name + "\":" + section;
                 }
                 text += "}";
                 last_mind_agent_ = agent;
                 last_mind_ = *mind;
                 return text;
               },
               bytes});
}

void WsClient::write_next() {
  if (busy_ || !open_ || pending_.empty()) return;
  auto it = pending_.begin();
  Pending pending = std::move(it->second);
  pending_.erase(it);
  writing_ = pending.make();
  pending_bytes_ -= pending.bytes;
  pending_bytes_ += writing_.size();
  busy_ = true;
  ws_.text(true);
  ws_.async_write(boost::asio::buffer(writing_),
                  [self = shared_from_this()](beast::error_code ec, std::size_t) {
                    self->busy_ = false;
                    self->pending_bytes_ -= self->writing_.size();
                    std::string().swap(self->writing_);
                    if (ec) {
                      self->open_ = false;
                      return;
                    }
                    ++self->sent_;
                    self->write_next();
                  });
}

void WsClient::close() {
  if (!open_) return;
  open_ = false;
  beast::get_lowest_layer(ws_).cancel();
  beast::error_code ec;
  beast::get_lowest_layer(ws_).socket().close(ec);
}

ClientStats WsClient::stats() const {
  return {pending_bytes_.load(), sent_.load(), coalesced_.load()};
}

}  // namespace teamd::inspector
