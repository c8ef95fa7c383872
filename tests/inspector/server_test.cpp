// The inspector's HTTP and WebSocket API over real loopback with a Beast client: the page
// and snapshots, mind deltas, pause / step / resume, the token rule, a client that never reads.
#include <gtest/gtest.h>

#include "beast_client.h"
#include "inspected_mas.h"
#include "inspector_server.h"

namespace teamd {
namespace {

using nlohmann::json;
using testing::eventually;
using testing::http_get;
using testing::InspectedAgentSource;
using testing::of_type;
using testing::WsTestClient;

// A MAS with an inspector server on a free loopback port, run on a thread.
struct ServedMas {
  explicit ServedMas(const std::vector<InspectedAgentSource>& agents,
                     inspector::InspectorOptions o = {}, RuntimeOptions runtime = {}) {
    runtime.output = [](std::string_view) {};
    runtime.max_time_s = 60;
    runtime.exit_when_idle = false;
    mas = std::make_unique<Runtime>(runtime);
    for (const auto& source : agents) {
      ParseOptions parse_options;
      parse_options.warn_singletons = false;
      auto program = parse_agent_text(source.text, source.name + ".asl", parse_options);
      EXPECT_TRUE(program.ok()) << source.name;
      if (program.ok())
        (void)mas->add_agent(source.name, *program.value, "file:" + source.name + ".asl");
    }
    o.port = 0;
    if (o.period_ms == 250) o.period_ms = 20;
    server = std::make_unique<inspector::InspectorServer>(*mas, o);
    auto started = server->start();
    EXPECT_TRUE(started.ok()) << (started ? "" : started.error().message);
    thread = std::thread([this] { mas->run(); });
  }
  ~ServedMas() {
    mas->stop(0);
    if (thread.joinable()) thread.join();
    server.reset();
  }
  std::unique_ptr<Runtime> mas;
  std::unique_ptr<inspector::InspectorServer> server;
  std::thread thread;
  std::uint16_t port() const { return server->port(); }
};

const std::vector<InspectedAgentSource> ticking = {
    {"ticker", "mood(calm)[source(self)].\n!tick(0).\n+!tick(N) <- .wait(15); !tick(N+1).\n"},
    {"counter", "n(0).\n!count.\n+!count : n(N) <- -+n(N+1); .wait(1); !count.\n"},
};

TEST(InspectorAddress, BareIsLoopback3272AndHostPortParse) {
  auto bare = inspector::parse_inspect_address("");
  ASSERT_TRUE(bare.ok());
  EXPECT_EQ(bare->host, "127.0.0.1");
  EXPECT_EQ(bare->port, 3272);
  auto port = inspector::parse_inspect_address("8080");
  EXPECT_EQ(port->host, "127.0.0.1");
  EXPECT_EQ(port->port, 8080);
  auto both = inspector::parse_inspect_address("0.0.0.0:99");
  EXPECT_EQ(both->host, "0.0.0.0");
  EXPECT_EQ(both->port, 99);
  EXPECT_FALSE(inspector::parse_inspect_address("host:port").ok());
  EXPECT_FALSE(inspector::parse_inspect_address("70000").ok());
  EXPECT_TRUE(inspector::is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(inspector::is_loopback_host("::1"));
  EXPECT_TRUE(inspector::is_loopback_host("localhost"));
  EXPECT_FALSE(inspector::is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(inspector::is_loopback_host("192.168.1.2"));
}

TEST(InspectorServer, ServesThePageFromTheBinaryAndSnapshotsOverHttp) {
  ServedMas served(ticking);
  auto page = http_get(served.port(), "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("teamd inspector"), std::string::npos);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(http_get(served.port(), "/app.js").status, 200);
  EXPECT_EQ(http_get(served.port(), "/style.css").status, 200);
  EXPECT_EQ(http_get(served.port(), "/../CMakeLists.txt").status, 404);  // nothing from disk
  EXPECT_EQ(http_get(served.port(), "/nothing").status, 404);
  auto mas = json::parse(http_get(served.port(), "/api/mas").body);
  ASSERT_EQ(mas["agents"].size(), 2u);
  EXPECT_EQ(mas["agents"][0]["name"], "counter");
  auto mind = json::parse(http_get(served.port(), "/api/mind?agent=ticker&plans=1").body);
  EXPECT_EQ(mind["agent"], "ticker");
  ASSERT_FALSE(mind["beliefs"].empty());
  EXPECT_EQ(mind["beliefs"][0]["text"], "mood(calm)[source(self)]");
  EXPECT_EQ(mind["plans"].size(), 1u);
  EXPECT_EQ(http_get(served.port(), "/api/mind?agent=nobody").status, 404);
}

TEST(InspectorServer, TheWebSocketSendsMasSnapshotsThenMindDeltas) {
  ServedMas served(ticking);
  WsTestClient ws;
  ASSERT_TRUE(ws.connect(served.port())) << ws.error;
  auto hello = ws.read_until(of_type("hello"));
  ASSERT_TRUE(hello);
  EXPECT_FALSE((*hello)["control"].get<bool>());
  auto mas = ws.read_until(of_type("mas"));
  ASSERT_TRUE(mas);
  EXPECT_EQ((*mas)["agents"].size(), 2u);
  ws.send({{"view", "mind"}, {"agent", "ticker"}});
  auto first = ws.read_until(of_type("mind"));
  ASSERT_TRUE(first);
  EXPECT_FALSE((*first)["delta"].get<bool>());
  EXPECT_TRUE(first->contains("beliefs"));
  EXPECT_TRUE(first->contains("intentions"));
  // The ticker's beliefs stay as they are while its cycles go on: later minds are deltas
  // without them.
  auto delta = ws.read_until(
      [](const json& m) { return m.value("type", "") == "mind" && m.contains("cycle"); });
  ASSERT_TRUE(delta);
  EXPECT_TRUE((*delta)["delta"].get<bool>());
  EXPECT_FALSE(delta->contains("beliefs"));
  ws.send({{"get", "history"}, {"agent", "ticker"}});
  auto history = ws.read_until(of_type("history"));
  ASSERT_TRUE(history);
  EXPECT_FALSE((*history)["minds"].empty());  // kept while the client watches the mind
  ws.send({{"get", "plans"}, {"agent", "ticker"}});
  auto plans = ws.read_until(of_type("plans"));
  ASSERT_TRUE(plans);
  EXPECT_EQ((*plans)["plans"][0]["line"], 3);
}

TEST(InspectorServer, PauseStepAndResumeOverTheWebSocket) {
  inspector::InspectorOptions o;
  o.control = true;
  ServedMas served(ticking, o);
  WsTestClient ws;
  ASSERT_TRUE(ws.connect(served.port()));
  ws.send({{"control", "pause"}, {"agent", ""}});
  ASSERT_TRUE(ws.read_until(of_type("control")));
  auto cycles_of = [&](const std::string& agent) {
    auto m = ws.read_until(of_type("mas"));
    for (const auto& a : (*m)["agents"])
      if (a["name"] == agent) return a["cycles"].get<std::uint64_t>();
    return std::uint64_t{0};
  };
  auto paused = ws.read_until(
      [](const json& m) { return m.value("type", "") == "mas" && m["paused"].get<bool>(); });
  ASSERT_TRUE(paused);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  const auto before = cycles_of("counter");
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  EXPECT_EQ(cycles_of("counter"), before);
  ws.send({{"control", "step"}, {"agent", "counter"}});
  ASSERT_TRUE(ws.read_until(of_type("control")));
  ASSERT_TRUE(eventually([&] { return cycles_of("counter") == before + 1; }, 5));
  ws.send({{"control", "resume"}, {"agent", ""}});
  ASSERT_TRUE(eventually([&] { return cycles_of("counter") > before + 10; }, 5));
}

TEST(InspectorServer, ThePagesAreToldHowTheMasEnded) {
  ServedMas served(ticking);
  WsTestClient ws;
  ASSERT_TRUE(ws.connect(served.port()));
  ASSERT_TRUE(ws.read_until(of_type("mas")));
  served.mas->stop(3);
  served.thread.join();
  served.server->finish(3, 100);
  auto ended = ws.read_until(of_type("ended"), 5);
  ASSERT_TRUE(ended);
  EXPECT_EQ((*ended)["status"], 3);
}

TEST(InspectorServer, ControlsAreRefusedWithoutInspectControl) {
  ServedMas served(ticking);
  WsTestClient ws;
  ASSERT_TRUE(ws.connect(served.port()));
  ws.send({{"control", "pause"}, {"agent", ""}});
  auto error = ws.read_until(of_type("error"));
  ASSERT_TRUE(error);
  EXPECT_NE((*error)["message"].get<std::string>().find("--inspect-control"), std::string::npos);
  auto mas = ws.read_until(of_type("mas"));
  EXPECT_FALSE((*mas)["paused"].get<bool>());
}

TEST(InspectorServer, ANonLoopbackAddressNeedsAToken) {
  RuntimeOptions options;
  Runtime runtime(options);
  inspector::InspectorOptions o;
  o.host = "0.0.0.0";
  o.port = 0;
  inspector::InspectorServer refused(runtime, o);
  auto started = refused.start();
  ASSERT_FALSE(started.ok());
  EXPECT_NE(started.error().message.find("--inspect-token"), std::string::npos);
  o.token = "s3cret";
  inspector::InspectorServer allowed(runtime, o);
  EXPECT_TRUE(allowed.start().ok());
}

TEST(InspectorServer, WithATokenEveryRequestMustCarryIt) {
  inspector::InspectorOptions o;
  o.token = "s3cret";
  ServedMas served(ticking, o);
  EXPECT_EQ(http_get(served.port(), "/").status, 401);
  EXPECT_EQ(http_get(served.port(), "/api/mas").status, 401);
  EXPECT_EQ(http_get(served.port(), "/?token=wrong").status, 401);
  EXPECT_EQ(http_get(served.port(), "/?token=s3cret").status, 200);
  EXPECT_EQ(http_get(served.port(), "/api/mas", {{"X-Teamd-Token", "s3cret"}}).status, 200);
  EXPECT_EQ(http_get(served.port(), "/api/mas", {{"Authorization", "Bearer s3cret"}}).status, 200);
  WsTestClient refused;
  EXPECT_FALSE(refused.connect(served.port(), "/ws"));
  WsTestClient allowed;
  EXPECT_TRUE(allowed.connect(served.port(), "/ws?token=s3cret")) << allowed.error;
  EXPECT_EQ(served.server->url().substr(served.server->url().size() - 13), "?token=s3cret");
}

TEST(InspectorServer, AClientThatNeverReadsStaysBoundedAndDoesNotSlowTheAgents) {
  // A mind of about 300 KB, sent every 5 ms to a client that reads nothing.
  std::string big = "!fill(0).\n+!fill(N) : N < 3000 <- +item(N, \"";
  big +=
      std::string(80, 'x') + "\"); !fill(N+1).\n+!fill(_) <- !spin.\n+!spin <- .wait(1); !spin.\n";
  inspector::InspectorOptions o;
  o.period_ms = 5;
  ServedMas served(std::vector<InspectedAgentSource>{{"big", big}, ticking[1]}, o);
  WsTestClient stuck;
  ASSERT_TRUE(stuck.connect(served.port()));
  stuck.socket().set_option(boost::asio::socket_base::receive_buffer_size(4096));
  stuck.send({{"view", "mind"}, {"agent", "big"}});
  auto counter_cycles = [&] {
    auto mas = json::parse(testing::http_get(served.port(), "/api/mas").body);
    for (const auto& a : mas["agents"])
      if (a["name"] == "counter") return a["cycles"].get<std::uint64_t>();
    return std::uint64_t{0};
  };
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto at_start = counter_cycles();
  // At least 1.5 s, and until the client's socket is full and snapshots are being replaced
  // (a slow build, e.g. under a sanitizer, fills the big agent's beliefs later).
  std::size_t most = 0;
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& c : served.server->clients()) most = std::max(most, c.pending_bytes);
    auto now = served.server->clients();
    if (i >= 30 && !now.empty() && now[0].coalesced > 20) break;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto at_end = counter_cycles();
  auto clients = served.server->clients();
  ASSERT_EQ(clients.size(), 1u);
  std::printf(
      "stuck client: at most %zu bytes pending, %zu messages written, %zu coalesced; counter ran "
      "%llu cycles\n",
      most, clients[0].sent, clients[0].coalesced,
      static_cast<unsigned long long>(at_end - at_start));
  EXPECT_GT(clients[0].coalesced, 20u);   // snapshots replaced, not queued
  EXPECT_LT(most, std::size_t{3} << 20);  // one being written and one of each kind waiting
  // The counter waits 1 ms a cycle pair: hundreds of cycles a second, stuck client or not.
  EXPECT_GT(static_cast<double>(at_end - at_start), 200 * seconds);
}

}  // namespace
}  // namespace teamd
