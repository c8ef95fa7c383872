// The inspector's server: the listener, HTTP (the page, /api/...), the WebSocket upgrade,
// and the tick that takes snapshots for what the clients watch (nothing when none is).
#include "inspector_server.h"

#include <teamd/inspection.h>

#include <algorithm>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cctype>
#include <mutex>
#include <set>

#include "team_view.h"
#include "web_assets.h"
#include "ws_client.h"

namespace teamd::inspector {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using asio::ip::tcp;
using nlohmann::json;

bool is_loopback_host(const std::string& host) {
  if (host == "localhost") return true;
  beast::error_code ec;
  const auto address = asio::ip::make_address(host, ec);
  return !ec && address.is_loopback();
}

Expected<InspectorOptions> parse_inspect_address(std::string_view text, InspectorOptions base) {
  std::string host = base.host.empty() ? "127.0.0.1" : base.host, port_text(text);
  if (text.empty()) return base;
  if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    host = std::string(text.substr(0, colon));
    port_text = std::string(text.substr(colon + 1));
    if (host.size() > 2 && host.front() == '[' && host.back() == ']')
      host = host.substr(1, host.size() - 2);
  }
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 0 || port > 65535)
    return Error{"--inspect: not a port: " + port_text +
                 " (give [[HOST:]PORT], e.g. 127.0.0.1:3272)"};
  if (host.empty()) return Error{"--inspect: no host before ':'"};
  base.host = host;
  base.port = static_cast<std::uint16_t>(port);
  return base;
}

namespace {

// "a=1&b=x%20y" -> the value of `key` ("" when absent).
std::string query_value(std::string_view target, std::string_view key) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    const auto eq = pair.find('=');
    if (pair.substr(0, eq) != key) continue;
    std::string value;
    std::string_view raw = eq == std::string_view::npos ? std::string_view() : pair.substr(eq + 1);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      auto hex = [](char c) {
        return std::isxdigit(static_cast<unsigned char>(c))
                   ? (c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10)
                   : -1;
      };
      if (raw[i] == '%' && i + 2 < raw.size() && hex(raw[i + 1]) >= 0 && hex(raw[i + 2]) >= 0) {
        value += static_cast<char>(hex(raw[i + 1]) * 16 + hex(raw[i + 2]));
        i += 2;
      } else {
        value += raw[i] == '+' ? ' ' : raw[i];
      }
    }
    return value;
  }
  return {};
}

// Beast 1.74 speaks boost::string_view.
std::string_view std_view(beast::string_view s) { return {s.data(), s.size()}; }
beast::string_view beast_view(std::string_view s) { return {s.data(), s.size()}; }

bool same_token(std::string_view a,
                std::string_view b) {  // in time independent of where they differ
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

bool holds_team_beliefs(const inspect::MindSnapshot& mind) {
  for (const auto& b : mind.beliefs)
    if (b.key == "team/3" || b.key == "initiator/2" || b.key == "mission/2" ||
        b.key == "task_status/2")
      return true;
  return false;
}

}  // namespace

struct InspectorServer::State : std::enable_shared_from_this<State> {
  State(Runtime& r, InspectorOptions o, RobotSource rs)
      : options(std::move(o)),
        robots(std::move(rs)),
        inspection(std::make_unique<Inspection>(r)),
        acceptor(inspection->io_context()),
        tick_timer(inspection->io_context()),
        io(inspection->io_context()) {}

  InspectorOptions options;
  RobotSource robots;
  std::unique_ptr<Inspection> inspection;
  tcp::acceptor acceptor;
  asio::steady_timer tick_timer;
  asio::io_context& io;  // the runtime's
  std::uint16_t port = 0;
  mutable std::mutex clients_mutex;  // clients: io thread writes, stats() reads
  std::vector<std::shared_ptr<WsClient>> clients;
  TeamTracker team;
  std::set<std::string> minds_in_flight, watched;
  std::set<std::string> team_agents;  // those whose minds held teamwork beliefs last time
  bool team_in_flight = false;
  std::uint64_t ticks = 0;
  std::uint64_t team_every = 4;

  bool authorised(const http::request<http::string_body>& request) const {
    if (options.token.empty()) return true;
    if (same_token(query_value(std_view(request.target()), "token"), options.token)) return true;
    if (auto it = request.find("X-Teamd-Token");
        it != request.end() && same_token(std_view(it->value()), options.token))
      return true;
    if (auto it = request.find(http::field::authorization); it != request.end())
      return same_token(std_view(it->value()), "Bearer " + options.token);
    return false;
  }

  void accept();
  void tick();
  void request_minds();
  void request_team(bool all_agents);
  void on_message(WsClient& client, const std::string& text);
  void reply(WsClient& client, json message) {
    client.send("reply", std::make_shared<const std::string>(message.dump()));
  }
  void shutdown() {
    beast::error_code ec;
    acceptor.close(ec);
    tick_timer.cancel();
    std::lock_guard lock(clients_mutex);
    for (auto& c : clients) c->close();
    clients.clear();
    inspection.reset();
  }
};

namespace {

// One HTTP connection: requests until it closes or upgrades to a WebSocket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, std::shared_ptr<InspectorServer::State> state)
      : stream_(std::move(socket)), state_(std::move(state)) {}
  void read() {
    parser_.emplace();
    parser_->body_limit(64 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (!ec) self->handle(self->parser_->release());
                     });
  }

 private:
  void respond(http::status status, std::string_view type, std::string body, bool keep_alive) {
    auto response = std::make_shared<http::response<http::string_body>>(status, 11);
    response->set(http::field::server, "teamd-inspector");
    response->set(http::field::content_type, beast_view(type));
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(keep_alive);
    response->body() = std::move(body);
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
                        if (ec || !response->keep_alive()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->read();
                      });
  }

  void handle(http::request<http::string_body> request) {
    auto state = state_.lock();
    if (!state || !state->inspection) return;
    const bool keep = request.keep_alive();
    if (!state->authorised(request))
      return respond(http::status::unauthorized, "text/plain",
                     "teamd inspector: a token is needed (?token=T)\n", false);
    const std::string_view target = std_view(request.target());
    const std::string path(target.substr(0, target.find('?')));
    if (path == "/ws" && beast::websocket::is_upgrade(request)) {
      stream_.expires_never();
      std::weak_ptr<InspectorServer::State> weak = state;
      auto client = std::make_shared<WsClient>(stream_.release_socket(),
                                               [weak](WsClient& c, const std::string& text) {
                                                 if (auto s = weak.lock()) s->on_message(c, text);
                                               });
      {
        std::lock_guard lock(state->clients_mutex);
        state->clients.push_back(client);
      }
      client->accept(std::move(request));
      json hello = {{"type", "hello"},
                    {"control", state->options.control},
                    {"period_ms", state->options.period_ms}};
      client->send("hello", std::make_shared<const std::string>(hello.dump()));
      client->send("mas",
                   std::make_shared<const std::string>(mas_json(state->inspection->mas()).dump()));
      return;
    }
    if (request.method() != http::verb::get)
      return respond(http::status::method_not_allowed, "text/plain", "GET only\n", false);
    if (path == "/api/mas")
      return respond(http::status::ok, "application/json",
                     mas_json(state->inspection->mas()).dump(), keep);
    if (path == "/api/robots")
      return respond(
          http::status::ok, "application/json",
          robots_json(state->robots ? state->robots() : std::vector<nxt::RobotStatus>{}).dump(),
          keep);
    if (path == "/api/mind") {
      asio::io_context& io = state->io;
      const bool plans = query_value(target, "plans") == "1";
      auto self = shared_from_this();
      const bool found = state->inspection->request_mind(
          query_value(target, "agent"), {.plans = plans},
          [self, &io, keep, plans](inspect::MindSnapshot mind) {
            asio::post(io, [self, keep, plans, mind = std::move(mind)] {
              json body = mind_json(mind);
              if (plans) body["plans"] = plans_json(mind)["plans"];
              self->respond(http::status::ok, "application/json", body.dump(), keep);
            });
          });
      if (!found)
        respond(http::status::not_found, "application/json", R"({"error":"no such agent"})", keep);
      return;
    }
    if (const WebAsset* asset = find_web_asset(path))
      return respond(http::status::ok, asset->content_type, std::string(asset->body), keep);
    respond(http::status::not_found, "text/plain", "not found\n", keep);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::weak_ptr<InspectorServer::State> state_;
};

}  // namespace

void InspectorServer::State::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted || !self->acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), self)->read();
    self->accept();
  });
}

void InspectorServer::State::on_message(WsClient& client, const std::string& text) {
  json message = json::parse(text, nullptr, false);
  if (!message.is_object())
    return reply(client, {{"type", "error"}, {"message", "not a JSON object"}});
  const std::string agent = message.value("agent", "");
  if (message.contains("view")) {
    client.view = message.value("view", "mas");
    client.agent = agent;
    tick_timer.cancel();  // a snapshot for the new view at once (the tick re-arms itself)
    return;
  }
  const std::string get = message.value("get", "");
  if (get == "plans") {
    std::weak_ptr<WsClient> weak = client.shared_from_this();
    asio::io_context& io = this->io;
    const bool found =
        inspection->request_mind(agent, {.plans = true}, [weak, &io](inspect::MindSnapshot mind) {
          asio::post(io, [weak, mind = std::move(mind)] {
            if (auto c = weak.lock())
              c->send("plans", std::make_shared<const std::string>(plans_json(mind).dump()));
          });
        });
    if (!found) reply(client, {{"type", "error"}, {"message", "no agent " + agent}});
    return;
  }
  if (get == "history") {
    json minds = json::array();
    for (const auto& mind : inspection->history(agent)) minds.push_back(mind_json(mind));
    client.send(
        "history",
        std::make_shared<const std::string>(
            json{{"type", "history"}, {"agent", agent}, {"minds", std::move(minds)}}.dump()));
    return;
  }
  const std::string control = message.value("control", "");
  if (!control.empty()) {
    if (!options.control)
      return reply(client,
                   {{"type", "error"}, {"message", "controls are off (teamd --inspect-control)"}});
    if (control == "pause")
      inspection->pause(agent);
    else if (control == "step")
      inspection->step(agent);
    else if (control == "resume")
      inspection->resume(agent);
    else
      return reply(client, {{"type", "error"}, {"message", "unknown control " + control}});
    reply(client, {{"type", "control"}, {"control", control}, {"agent", agent}, {"ok", true}});
    client.send("mas", std::make_shared<const std::string>(mas_json(inspection->mas()).dump()));
    return;
  }
  reply(client, {{"type", "error"}, {"message", "unknown request"}});
}

void InspectorServer::State::request_minds() {
  std::set<std::string> wanted;
  for (const auto& c : clients)
    if (c->view == "mind" && !c->agent.empty()) wanted.insert(c->agent);
  for (const std::string& agent : watched)  // the history is kept only while someone looks
    if (!wanted.count(agent)) inspection->watch(agent, false);
  for (const std::string& agent : wanted)
    if (!watched.count(agent)) inspection->watch(agent, true);
  watched = wanted;
  std::weak_ptr<State> weak = weak_from_this();
  asio::io_context& io = this->io;
  for (const std::string& agent : wanted) {
    if (minds_in_flight.count(agent)) continue;  // the last one is not back yet: no pile-up
    const bool found =
        inspection->request_mind(agent, {}, [weak, &io, agent](inspect::MindSnapshot mind) {
          asio::post(io, [weak, agent, mind = std::move(mind)] {
            auto self = weak.lock();
            if (!self || !self->inspection) return;
            self->minds_in_flight.erase(agent);
            auto sections = std::make_shared<const MindSections>(mind_sections(mind));
            for (auto& c : self->clients)
              if (c->view == "mind" && c->agent == agent) c->send_mind(agent, sections);
          });
        });
    if (found) minds_in_flight.insert(agent);
  }
}

void InspectorServer::State::request_team(bool all_agents) {
  if (team_in_flight) return;
  const std::vector<std::string> names =
      all_agents ? inspection->agent_names()
                 : std::vector<std::string>(team_agents.begin(), team_agents.end());
  struct Gather {
    std::mutex mutex;
    std::vector<inspect::MindSnapshot> minds;
    std::size_t left = 0;
  };
  auto gather = std::make_shared<Gather>();
  gather->left = names.size();
  std::weak_ptr<State> weak = weak_from_this();
  asio::io_context& io = this->io;
  auto done = [weak, &io, gather] {
    asio::post(io, [weak, gather] {
      auto self = weak.lock();
      if (!self || !self->inspection) return;
      self->team_in_flight = false;
      self->team_agents.clear();
      for (const auto& mind : gather->minds)
        if (holds_team_beliefs(mind)) self->team_agents.insert(mind.agent);
      auto text = std::make_shared<const std::string>(
          self->team.update(gather->minds, self->inspection->mission_ms()).dump());
      for (auto& c : self->clients)
        if (c->view == "team") c->send("team", text);
    });
  };
  team_in_flight = true;
  if (names.empty()) return done();
  for (const std::string& name : names) {
    auto arrive = [gather, done](std::optional<inspect::MindSnapshot> mind) {
      std::lock_guard lock(gather->mutex);
      if (mind) gather->minds.push_back(std::move(*mind));
      if (--gather->left == 0) done();
    };
    if (!inspection->request_mind(name, {},
                                  [arrive](inspect::MindSnapshot m) { arrive(std::move(m)); }))
      arrive(std::nullopt);
  }
}

void InspectorServer::State::tick() {
  tick_timer.expires_after(std::chrono::microseconds(static_cast<long>(options.period_ms * 1000)));
  tick_timer.async_wait([weak = weak_from_this()](beast::error_code) {
    auto self = weak.lock();
    if (!self || !self->inspection || !self->acceptor.is_open()) return;
    {
      std::lock_guard lock(self->clients_mutex);
      std::erase_if(self->clients, [](const auto& c) {
        return !c->open() && c->stats().pending_bytes == 0 && c.use_count() == 1;
      });
    }
    if (!self->clients.empty() && !self->inspection->stopping()) {
      auto mas = std::make_shared<const std::string>(mas_json(self->inspection->mas()).dump());
      bool team = false, robots = false;
      for (auto& c : self->clients) {
        c->send("mas", mas);
        team |= c->view == "team";
        robots |= c->view == "robots";
      }
      self->request_minds();
      // The team's timeline needs every change seen: followed once a second while anyone
      // is connected, every tick while someone looks at it.
      // Which agents: all while the tab is open, and every 10 s; else those that held
      // teamwork beliefs last time (a MAS without a team costs a scan every 10 s).
      ++self->ticks;
      const bool full = team || self->ticks % (10 * self->team_every) == 1;
      if (full || (self->ticks % self->team_every == 0 && !self->team_agents.empty()))
        self->request_team(full);
      if (robots && self->robots) {
        auto text = std::make_shared<const std::string>(robots_json(self->robots()).dump());
        for (auto& c : self->clients)
          if (c->view == "robots") c->send("robots", text);
      }
    }
    self->tick();
  });
}

InspectorServer::InspectorServer(Runtime& runtime, InspectorOptions options, RobotSource robots)
    : state_(std::make_shared<State>(runtime, std::move(options), std::move(robots))) {}

InspectorServer::~InspectorServer() { state_->shutdown(); }

Expected<bool> InspectorServer::start() {
  const InspectorOptions& o = state_->options;
  if (!is_loopback_host(o.host) && o.token.empty())
    return Error{"--inspect " + o.host +
                 ": not a loopback address; give --inspect-token T (the page then needs ?token=T)"};
  beast::error_code ec;
  const std::string host = o.host == "localhost" ? "127.0.0.1" : o.host;
  const auto address = asio::ip::make_address(host, ec);
  if (ec) return Error{"--inspect: not an IP address: " + o.host};
  const tcp::endpoint endpoint(address, o.port);
  state_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) state_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) state_->acceptor.bind(endpoint, ec);
  if (!ec) state_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return Error{"--inspect " + o.host + ":" + std::to_string(o.port) + ": " + ec.message()};
  state_->port = state_->acceptor.local_endpoint().port();
  state_->team_every =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(1000 / std::max(1.0, o.period_ms)));
  state_->accept();
  state_->tick();
  return true;
}

std::uint16_t InspectorServer::port() const { return state_->port; }

void InspectorServer::finish(int status, double linger_ms) {
  if (state_->clients.empty() || !state_->inspection) return;
  asio::io_context& io = state_->io;
  io.restart();
  auto ended =
      std::make_shared<const std::string>(json{{"type", "ended"}, {"status", status}}.dump());
  auto mas = std::make_shared<const std::string>(mas_json(state_->inspection->mas()).dump());
  for (auto& c : state_->clients) {
    c->send("mas", mas);
    c->send("zz_ended", ended);  // after the last snapshot: slots are written in key order
  }
  state_->tick_timer.cancel();
  // Until every page has taken it (usually at once), at most linger_ms.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<long>(linger_ms * 1000));
  auto written = [this] {
    for (const auto& c : state_->clients)
      if (c->open() && !c->idle()) return false;
    return true;
  };
  while (!written() && std::chrono::steady_clock::now() < deadline)
    io.run_one_for(std::chrono::milliseconds(5));
}

std::string InspectorServer::url() const {
  const std::string& host = state_->options.host;
  const bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port()) + "/" +
         (state_->options.token.empty() ? "" : "?token=" + state_->options.token);
}

std::vector<ClientStats> InspectorServer::clients() const {
  std::lock_guard lock(state_->clients_mutex);
  std::vector<ClientStats> out;
  for (const auto& c : state_->clients) out.push_back(c->stats());
  return out;
}

}  // namespace teamd::inspector
