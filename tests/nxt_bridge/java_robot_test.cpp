// The plain-Java robot logic (nxt_bridge/robot/src) compiled with the JDK and run as a robot
// over loopback TCP with LeJOS PACKET framing and java.io's DataStreams, driven by the C++
// bridge. Skipped when javac is absent.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "link/faulty_link.h"
#include "link/link_factory.h"
#include "session/robot_session.h"
#include "test_loop.h"
#include "wire/message_codec.h"

namespace teamd::nxt {
namespace {

using testing::Loop;
using testing::Recorder;
using testing::wait_until;

// A `java` child process whose stdout we read; killed on destruction.
class JavaRobot {
 public:
  JavaRobot(const std::string& classes, const char* name, const char* role,
            const char* connections) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], 1);
      close(fds[0]);
      execlp("java", "java", "-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC", "-cp", classes.c_str(),
             "teamd.nxt.harness.TcpRobot", "--name", name, "--role", role, "--connections",
             connections, static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    out_ = fdopen(fds[0], "r");
  }
  ~JavaRobot() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
    if (out_) fclose(out_);
  }
  // "listening on tcp://127.0.0.1:PORT" -> the URL.
  std::string url() {
    char line[256] = {0};
    if (!out_ || !fgets(line, sizeof line, out_)) return {};
    std::string s(line);
    const std::string prefix = "listening on ";
    if (s.rfind(prefix, 0) != 0) return {};
    s = s.substr(prefix.size());
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
  }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
};

class JavaRobotTest : public ::testing::Test {
 protected:
  // Compiles once per source version: ctest runs each test in its own process, so the
  // classes are cached under /tmp by a hash of the sources, behind a lock file.
  static void SetUpTestSuite() {
    if (std::system("command -v javac >/dev/null 2>&1 && command -v java >/dev/null 2>&1") != 0)
      return;
    const std::string robot = std::string(TEAMD_SOURCE_DIR) + "/nxt_bridge/robot";
    std::vector<std::string> sources;
    for (const auto& e : std::filesystem::directory_iterator(robot + "/src/teamd/nxt/robot")) {
      sources.push_back(e.path().string());
    }
    sources.push_back(robot + "/harness/teamd/nxt/harness/TcpRobot.java");
    std::sort(sources.begin(), sources.end());
    std::string all;
    for (const auto& f : sources) {
      std::ifstream in(f);
      all += f + std::string(std::istreambuf_iterator<char>(in), {});
    }
    classes_ = "/tmp/teamd-java-" + std::to_string(getuid()) + "-" +
               std::to_string(std::hash<std::string>{}(all));
    const int lock = open((classes_ + ".lock").c_str(), O_CREAT | O_RDWR, 0600);
    if (lock >= 0) flock(lock, LOCK_EX);
    if (std::filesystem::exists(classes_ + "/ok")) {
      compiled_ = true;
    } else {
      // --release 8: the robot classes must stay within what LeJOS NXJ's Java can run.
      std::string cmd =
          "javac -J-XX:TieredStopAtLevel=1 -J-XX:+UseSerialGC --release 8 -nowarn -d " + classes_;
      for (const auto& f : sources) cmd += " " + f;
      compiled_ = std::system(cmd.c_str()) == 0;
      if (compiled_) std::ofstream(classes_ + "/ok") << "ok\n";
    }
    if (lock >= 0) close(lock);  // releases the flock
  }
  void SetUp() override {
    if (classes_.empty()) GTEST_SKIP() << "javac or java not found";
    ASSERT_TRUE(compiled_) << "javac failed on nxt_bridge/robot";
  }
  static inline std::string classes_;
  static inline bool compiled_ = false;
};

TEST_F(JavaRobotTest, TheJavaDoctorAnswersEveryCommandOnceEvenAcrossADroppedLink) {
  JavaRobot java(classes_, "Doctor1", "doctor", "3");
  const std::string url = java.url();
  ASSERT_FALSE(url.empty()) << "the Java robot did not start";
  Loop loop;
  teamd::Clock clock(10);
  SessionOptions o;
  o.name = "Doctor1";
  o.url = url;
  o.backoff_initial_ms = 50;
  int links = 0;
  // The first link drops on its 4th write: commands under way must be resent, once.
  o.link_factory = [&]() -> Result<std::unique_ptr<RobotLink>> {
    auto link = make_link(loop.io.get_executor(), clock, url, "Doctor1");
    if (!link || ++links > 1) return link;
    LinkFaults f;
    f.drop_after_writes = 4;
    return make_faulty_link(std::move(*link), f, loop.io.get_executor(), clock);
  };
  Recorder rec;
  RobotSession session(loop.io, clock, o);
  rec.attach(session);
  session.start();
  std::vector<CommandId> ids = {
      session.command(Command::go_to(60, 100), rec.outcome()),
      session.command(Command::attend(30), rec.outcome()),
      session.command(Command::simple(CommandKind::beep), rec.outcome()),
      session.command(Command::go_to(25.5, 14.7), rec.outcome()),
      session.command(Command::simple(CommandKind::start_search), rec.outcome()),
  };
  ASSERT_TRUE(wait_until([&] { return rec.outcome_count() == ids.size(); }, 8000));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::lock_guard lock(rec.mutex);
    ASSERT_EQ(rec.outcomes[ids[i]].size(), 1u);
    EXPECT_EQ(rec.outcomes[ids[i]][0].ok, i != 4) << rec.outcomes[ids[i]][0].reason;
  }
  EXPECT_EQ(rec.outcome_of(ids[4])->reason, "not a rescuer");
  EXPECT_GE(rec.count<Hello>(), 2u) << "HELLO on each connection";
  EXPECT_GE(session.stats().connects, 2u);
  EXPECT_EQ(session.stats().bad_inputs, 0u);
  std::atomic<bool> stopped = false;
  session.stop([&] { stopped = true; });
  ASSERT_TRUE(wait_until([&] { return stopped.load(); }));
}

TEST_F(JavaRobotTest, TheJavaRescuerReportsAndAMalformedMessageGetsErrNotADeadReceiver) {
  JavaRobot java(classes_, "Rescuer", "rescuer", "2");
  const std::string url = java.url();
  ASSERT_FALSE(url.empty());
  Loop loop;
  teamd::Clock clock(10);
  {
    SessionOptions o;
    o.name = "Rescuer";
    o.url = url;
    Recorder rec;
    RobotSession session(loop.io, clock, o);
    rec.attach(session);
    session.start();
    const auto search = session.command(Command::simple(CommandKind::start_search), rec.outcome());
    ASSERT_TRUE(wait_until([&] { return rec.outcome_of(search).has_value(); }));
    EXPECT_TRUE(rec.outcome_of(search)->ok);
    EXPECT_EQ(rec.count<Found>(), 1u);
    EXPECT_EQ(rec.count<SearchEnd>(), 1u);
    std::atomic<bool> stopped = false;
    session.stop([&] { stopped = true; });  // polite close: the robot sees 00 00 and waits again
    ASSERT_TRUE(wait_until([&] { return stopped.load(); }));
  }
  // A raw link: malformed input, then a PING the receiver must still answer.
  auto link = make_link(loop.io.get_executor(), clock, url, "Rescuer");
  ASSERT_TRUE(link);
  std::optional<Status> connected;
  for (int attempt = 0; attempt < 50 && !(connected && *connected); ++attempt) {
    connected.reset();
    link = make_link(loop.io.get_executor(), clock, url, "Rescuer");
    (*link)->async_connect(1000, [&](Status st) { connected = st; });
    ASSERT_TRUE(wait_until([&] { return connected.has_value(); }));
    if (!*connected) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(connected && *connected);
  std::vector<std::uint8_t> bytes;
  for (const char* m : {"HELLO raw 1", "CMD 1 FLY", "PING 7"}) {
    ASSERT_TRUE(encode_message(m, pc_max_payload, bytes));
  }
  // A link belongs to its executor: every call on it from here on is posted to the loop.
  std::mutex mutex;
  std::vector<std::string> said;
  MessageDecoder decoder(robot_max_payload);
  std::vector<std::uint8_t> buffer(512);
  std::function<void()> read_more = [&] {
    (*link)->async_read_some(buffer, [&](Result<std::size_t> r) {
      if (!r) return;
      std::lock_guard lock(mutex);
      (void)decoder.feed(std::span(buffer.data(), *r), said);
      read_more();
    });
  };
  boost::asio::post(loop.io, [&] {
    (*link)->async_write(bytes, [](Status) {});
    read_more();
  });
  const bool answered = wait_until([&] {
    std::lock_guard lock(mutex);
    return said.size() >= 3;
  });
  {
    std::lock_guard lock(mutex);
    EXPECT_TRUE(answered) << said.size() << " messages";
    if (answered) {
      EXPECT_EQ(said[0].rfind("HELLO Rescuer rescuer 1 ", 0), 0u) << said[0];
      EXPECT_EQ(said[1].rfind("ERR ", 0), 0u) << said[1];
      EXPECT_EQ(said[2], "PONG 7");
    }
  }
  std::atomic<bool> aborted = false;
  boost::asio::post(loop.io, [&] {
    (*link)->abort();
    aborted = true;
  });
  EXPECT_TRUE(wait_until([&] { return aborted.load(); }));
}

}  // namespace
}  // namespace teamd::nxt
