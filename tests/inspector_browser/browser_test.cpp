// The inspector in a real browser: Debian's chromium, headless, driven over the DevTools
// protocol (a Beast WebSocket) while `teamd --fake-nxt --inspect` runs the rescue. Waits for
// the three agents, the rescuer's `found` belief, the team's outcome table and a claim that
// moves, three robots in the arena, then pauses and steps once; PNG screenshots of each view
// go to the build folder (inspector-screenshots/). Skipped only when chromium is absent.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/beast/core/detail/base64.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "inspector/beast_client.h"

extern char** environ;

namespace teamd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace teamd::testing;

std::uint16_t free_port() {
  boost::asio::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  return acceptor.local_endpoint().port();
}

// A child process, its stdout and stderr in `log`; killed (SIGKILL after SIGTERM) at the end.
struct Child {
  Child(const std::vector<std::string>& argv, const fs::path& log) {
    // The child truncates its log only once it runs: a previous run's log read before then
    // named that run's DevTools port (connection refused, seen under qemu at load 13).
    std::error_code ec;
    fs::remove(log, ec);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Child() {
    if (pid <= 0) return;
    kill(pid, SIGTERM);
    for (int i = 0; i < 50; ++i) {
      if (waitpid(pid, nullptr, WNOHANG) == pid) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  pid_t pid = -1;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One page of the browser over the DevTools protocol.
class DevTools {
 public:
  bool connect(std::uint16_t port, const std::string& path) { return ws_.connect(port, path); }
  json call(const std::string& method, json params = json::object()) {
    const int id = ++id_;
    ws_.send({{"id", id}, {"method", method}, {"params", std::move(params)}});
    auto reply = ws_.read_until([id](const json& m) { return m.value("id", 0) == id; }, 30);
    return reply ? *reply : json();
  }
  json eval(const std::string& expression) {
    json r = call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}});
    return r["result"]["result"].value("value", json());
  }
  // Polls a JavaScript condition every 100 ms.
  bool wait_for(const std::string& expression, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (eval(expression) == json(true)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }
  void screenshot(const fs::path& file) {
    // 1280 x 800 at three quarters: small enough for docs/images.
    json clip = {{"x", 0}, {"y", 0}, {"width", 1280}, {"height", 800}, {"scale", 0.75}};
    json r = call("Page.captureScreenshot", {{"format", "png"}, {"clip", clip}});
    const std::string data = r["result"].value("data", "");
    std::string png(boost::beast::detail::base64::decoded_size(data.size()), '\0');
    auto [written, read] =
        boost::beast::detail::base64::decode(png.data(), data.data(), data.size());
    png.resize(written);
    std::ofstream(file, std::ios::binary) << png;
  }

 private:
  WsTestClient ws_;
  int id_ = 0;
};

TEST(InspectorBrowser, TheRescueSeenInChromium) {
  const std::string chromium = TEAMD_CHROMIUM;
  if (chromium.empty() || !fs::exists(chromium))
    GTEST_SKIP()
        << "chromium is not installed (scripts/setup installs it): the browser test is skipped";
  const fs::path out = fs::path(TEAMD_BUILD_DIR) / "inspector-screenshots";
  fs::create_directories(out);
  const std::uint16_t port = free_port();
  Child teamd({TEAMD_BINARY, std::string(TEAMD_SOURCE_DIR) + "/agents/rescue.mas2j", "--fake-nxt",
               "--speed", "3", "--seed", "1", "--max-time", "120", "--inspect",
               "127.0.0.1:" + std::to_string(port), "--inspect-control"},
              out / "teamd.log");
  ASSERT_GT(teamd.pid, 0);
  const fs::path profile = out / "chromium-profile";
  fs::remove_all(profile);
  Child browser({chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
                 "--disable-dev-shm-usage", "--no-first-run", "--window-size=1280,900",
                 "--remote-debugging-port=0", "--user-data-dir=" + profile.string(), "about:blank"},
                out / "chromium.log");
  ASSERT_GT(browser.pid, 0);
  // "DevTools listening on ws://127.0.0.1:PORT/devtools/browser/ID"
  std::uint16_t devtools_port = 0;
  for (int i = 0; i < 300 && !devtools_port; ++i) {
    const std::string log = read_file(out / "chromium.log");
    if (auto at = log.find("ws://127.0.0.1:"); at != std::string::npos)
      devtools_port = static_cast<std::uint16_t>(std::stoi(log.substr(at + 15)));
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_NE(devtools_port, 0) << read_file(out / "chromium.log");
  // The page's target (about:blank) from the list of targets.
  std::string page_path;
  for (int i = 0; i < 50 && page_path.empty(); ++i) {
    for (const auto& t : json::parse(http_get(devtools_port, "/json/list").body))
      if (t.value("type", "") == "page") page_path = t["webSocketDebuggerUrl"].get<std::string>();
    if (page_path.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(page_path.empty());
  page_path = page_path.substr(page_path.find("/devtools/"));
  DevTools page;
  ASSERT_TRUE(page.connect(devtools_port, page_path));
  page.call("Page.enable");
  // teamd's inspector is up once its page answers.
  bool up = false;
  for (int i = 0; i < 100 && !up; ++i) {
    try {
      up = http_get(port, "/").status == 200;
    } catch (const std::exception&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ASSERT_TRUE(up) << read_file(out / "teamd.log");
  page.call("Page.navigate", {{"url", "http://127.0.0.1:" + std::to_string(port) + "/#mas"}});

  ASSERT_TRUE(page.wait_for("document.querySelectorAll('#agents tbody tr').length === 3", 20))
      << "three agents";
  EXPECT_TRUE(
      page.wait_for("[...document.querySelectorAll('#agents tbody td:nth-child(4)')].every(td => "
                    "td.textContent !== '')",
                    10))
      << "cycles per second";
  page.screenshot(out / "mas.png");

  page.eval(
      "location.hash = '#mind'; const s = document.querySelector('#mind-agent'); s.value = "
      "'rescuer';"
      "s.dispatchEvent(new Event('change')); true");
  ASSERT_TRUE(
      page.wait_for("[...document.querySelectorAll('#beliefs .belief')].some(e => "
                    "e.textContent.startsWith('found('))",
                    60))
      << "the rescuer's found belief\n"
      << read_file(out / "teamd.log");
  page.eval("document.querySelector('#belief-filter').value = ''; true");
  page.screenshot(out / "mind.png");

  page.eval("location.hash = '#team'; true");
  ASSERT_TRUE(
      page.wait_for("document.querySelectorAll('#tasks table.outcomes td.done').length > 0", 60))
      << "an outcome";
  ASSERT_TRUE(page.wait_for("document.querySelectorAll('#tasks .claims li').length > 0", 60))
      << "a claim";
  const json claims = page.eval(
      "[...document.querySelectorAll('#tasks .claims li')].map(e => e.textContent).join('|')");
  ASSERT_TRUE(page.wait_for(
      "[...document.querySelectorAll('#tasks .claims li')].map(e => e.textContent).join('|') !== " +
          claims.dump(),
      60))
      << "a claim that moves (from " << claims << ")";
  page.screenshot(out / "team.png");

  page.eval("location.hash = '#robots'; true");
  ASSERT_TRUE(page.wait_for("document.querySelectorAll('#arena g.robot').length === 3", 30))
      << "three robots";
  EXPECT_TRUE(page.wait_for("document.querySelectorAll('#arena .robot-truth').length === 3", 5))
      << "the fake world";
  page.screenshot(out / "robots.png");

  page.eval("location.hash = '#controls'; true");
  ASSERT_TRUE(page.wait_for("!document.querySelector('#controls-tab').hidden", 5));
  page.eval("document.querySelector('[data-control=pause]').click(); true");
  ASSERT_TRUE(page.wait_for("window.inspector.mas.paused === true", 10)) << "paused";
  const std::string total = "window.inspector.mas.agents.reduce((n, a) => n + a.cycles, 0)";
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const auto before = page.eval(total).get<long>();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_EQ(page.eval(total).get<long>(), before) << "no cycle while paused";
  page.eval("document.querySelector('[data-control=step]').click(); true");
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const auto after = page.eval(total).get<long>();
  std::printf("cycles of the three agents: %ld paused, %ld after one step\n", before, after);
  EXPECT_GT(after, before) << "a step (the robots' percepts give the agents work)";
  EXPECT_LE(after, before + 3) << "one cycle of each agent at most";
  page.screenshot(out / "controls.png");
  page.eval("document.querySelector('[data-control=resume]').click(); true");
  EXPECT_TRUE(page.wait_for("window.inspector.mas.paused === false", 10));
  for (const char* shot : {"mas.png", "mind.png", "team.png", "robots.png", "controls.png"})
    EXPECT_GT(fs::file_size(out / shot), 1000u) << shot;
}

}  // namespace
}  // namespace teamd
