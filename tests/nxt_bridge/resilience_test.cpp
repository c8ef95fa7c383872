// The bridge under faults: 1,000 commands through random link drops (each acknowledged and
// executed exactly once, none lost), bad robot input (logged with the robot's name and the
// bytes in hex, link reset, no crash), bt:// without Bluetooth, and one robot's failure not
// touching another.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <sstream>

#include "fake/fake_nxt.h"
#include "link/faulty_link.h"
#include "link/link_factory.h"
#include "session/robot_session.h"
#include "test_loop.h"

namespace teamd::nxt {
namespace {

using testing::Loop;
using testing::Recorder;
using testing::wait_until;

// Captures spdlog output for the test's lifetime.
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out_);
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  std::string text() {
    spdlog::default_logger()->flush();
    std::lock_guard lock(mutex_);
    return out_.str();
  }

 private:
  std::shared_ptr<spdlog::logger> previous_;
  std::mutex mutex_;
  std::ostringstream out_;
};

FakeOptions doctor(std::string name, std::string faults = "") {
  FakeOptions f;
  f.role = RobotRole::doctor;
  f.name = std::move(name);
  f.seed = 11;
  if (!faults.empty()) {
    auto plan = parse_fault_plan(faults);
    EXPECT_TRUE(plan) << plan.error().message;
    if (plan) f.faults = *plan;
  }
  return f;
}

TEST(Resilience, AThousandCommandsThroughRandomLinkDropsRunExactlyOnceEach) {
  Loop loop;
  teamd::Clock clock(teamd::testing::paced_speed(100));
  // Drops on both sides: the fake drops 1 % of messages it sends or receives, the bridge's
  // own link drops 0.5 % of its writes; writes leave in odd pieces.
  FakeNxt fake(loop.io, clock, doctor("Doctor1", "drop_prob=0.01,split=7"));
  auto url = fake.listen("tcp://127.0.0.1:0");
  ASSERT_TRUE(url);
  SessionOptions o;
  o.name = "Doctor1";
  o.url = *url;
  o.seed = 99;
  o.backoff_initial_ms = 100;
  o.backoff_max_ms = 800;
  std::uint64_t link_seed = 1;
  o.link_factory = [&]() -> Result<std::unique_ptr<RobotLink>> {
    auto link = make_link(loop.io.get_executor(), clock, *url, "Doctor1");
    if (!link) return link.error();
    LinkFaults faults;
    faults.drop_per_write = 0.005;
    faults.seed = ++link_seed;
    return make_faulty_link(std::move(*link), faults, loop.io.get_executor(), clock);
  };
  Recorder rec;
  RobotSession session(loop.io, clock, o);
  rec.attach(session);
  session.start();
  std::vector<CommandId> ids;
  for (int i = 0; i < 1000; ++i) {
    ids.push_back(session.command(
        i % 10 == 0 ? Command::simple(CommandKind::beep) : Command::attend(10), rec.outcome()));
  }
  ASSERT_TRUE(wait_until([&] { return rec.outcome_count() == 1000; }, 9000))
      << rec.outcome_count() << " of 1000 completed";
  const auto snap = fake.snapshot();
  for (auto id : ids) {
    std::lock_guard lock(rec.mutex);
    ASSERT_EQ(rec.outcomes[id].size(), 1u) << "command " << id << " completed more than once";
    EXPECT_TRUE(rec.outcomes[id][0].ok) << id << ": " << rec.outcomes[id][0].reason;
    auto it = snap.executions.find(id);
    ASSERT_NE(it, snap.executions.end()) << "command " << id << " never ran";
    EXPECT_EQ(it->second, 1) << "command " << id << " ran " << it->second << " times";
  }
  EXPECT_EQ(snap.executions.size(), 1000u);
  const auto stats = session.stats();
  EXPECT_GE(stats.disconnects, 3u) << "the faults should have dropped the link several times";
  EXPECT_GT(stats.resends, 0u);
  EXPECT_EQ(stats.outstanding, 0u);
  std::atomic<bool> stopped = false;
  session.stop([&] { stopped = true; });
  wait_until([&] { return stopped.load(); }, 2000);
  fake.stop();
}

struct BadInputCase {
  const char* fault;
  const char* expect_in_log;  // bytes or words the warning must show
  std::size_t connects = 2;   // refused attempts are not connections
};

class BadRobotInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadRobotInput, IsLoggedWithHexTheLinkIsResetAndTheSessionGoesOn) {
  LogCapture log;
  Loop loop;
  teamd::Clock clock(teamd::testing::paced_speed(50));
  FakeNxt fake(loop.io, clock, doctor("Doctor2", GetParam().fault));
  auto url = fake.listen("tcp://127.0.0.1:0");
  ASSERT_TRUE(url);
  SessionOptions o;
  o.name = "Doctor2";
  o.url = *url;
  o.backoff_initial_ms = 50;
  Recorder rec;
  RobotSession session(loop.io, clock, o);
  rec.attach(session);
  session.start();
  ASSERT_TRUE(wait_until([&] { return session.stats().connects >= GetParam().connects; }))
      << "the session reconnects after the bad input\n"
      << log.text();
  // The MAS goes on: a command still completes.
  const auto beep = session.command(Command::simple(CommandKind::beep), rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rec.outcome_of(beep).has_value(); }));
  EXPECT_TRUE(rec.outcome_of(beep)->ok);
  const std::string text = log.text();
  EXPECT_NE(text.find("nxt Doctor2"), std::string::npos) << text;
  EXPECT_NE(text.find(GetParam().expect_in_log), std::string::npos) << text;
  EXPECT_GE(rec.link_count(LinkState::disconnected) + rec.link_count(LinkState::connect_failed),
            1u);
  std::atomic<bool> stopped = false;
  session.stop([&] { stopped = true; });
  wait_until([&] { return stopped.load(); }, 2000);
  fake.stop();
}

INSTANTIATE_TEST_SUITE_P(
    Faults, BadRobotInput,
    ::testing::Values(
        BadInputCase{"corrupt_at=2", "invalid_byte"},
        BadInputCase{"garbage_at=2", "[bytes: 00 03 FF FE 80]"},
        BadInputCase{"oversize_at=2",
                     "oversize_packet: packet of 4000 bytes (limit 254) [bytes: A0 0F 41"},
        BadInputCase{"unknown_at=2", "unknown_message: 'FLY 1' [bytes: 46 4C 59 20 31]"},
        BadInputCase{"truncate_at=2", "truncated"},
        BadInputCase{"eos_at=2", "ended the stream (00 00)"},
        BadInputCase{"stall_after_msgs=2:6000", "heartbeat timeout"},
        BadInputCase{"drop_after_msgs=2", "link lost"},
        BadInputCase{"refuse_s=3", "connection attempt 1 failed", 1}),
    [](const auto& info) {
      std::string name = info.param.fault;
      return name.substr(0, name.find('='));
    });

TEST(Resilience, ABluetoothRobotOnAMachineWithoutBluetoothFailsClearlyAndOthersCarryOn) {
  LogCapture log;
  Loop loop;
  teamd::Clock clock(teamd::testing::paced_speed(100));
  Recorder bt_rec, tcp_rec;
  SessionOptions bt;
  bt.name = "Rescuer";
  bt.url = "bt://00:16:53:12:AD:91";
  bt.max_connect_attempts = 3;
  bt.backoff_initial_ms = 50;
  RobotSession bt_session(loop.io, clock, bt);
  bt_rec.attach(bt_session);
  FakeNxt fake(loop.io, clock, doctor("Doctor1"));
  auto url = fake.listen("tcp://127.0.0.1:0");
  ASSERT_TRUE(url);
  SessionOptions tcp;
  tcp.name = "Doctor1";
  tcp.url = *url;
  RobotSession tcp_session(loop.io, clock, tcp);
  tcp_rec.attach(tcp_session);
  bt_session.start();
  tcp_session.start();
  const auto lost =
      bt_session.command(Command::simple(CommandKind::start_search), bt_rec.outcome());
  const auto go = tcp_session.command(Command::go_to(40, 100), tcp_rec.outcome());
  ASSERT_TRUE(wait_until([&] { return bt_rec.link_count(LinkState::gave_up) == 1; }));
  ASSERT_TRUE(wait_until([&] { return tcp_rec.outcome_of(go).has_value(); }));
  EXPECT_TRUE(tcp_rec.outcome_of(go)->ok);
  ASSERT_TRUE(bt_rec.outcome_of(lost).has_value());
  EXPECT_FALSE(bt_rec.outcome_of(lost)->ok);
  EXPECT_EQ(bt_rec.link_count(LinkState::connect_failed), 3u);
  std::string reason;
  {
    std::lock_guard lock(bt_rec.mutex);
    reason = bt_rec.links.front().reason;
  }
  EXPECT_NE(reason.find("robot Rescuer (bt://00:16:53:12:AD:91/1)"), std::string::npos) << reason;
  if (reason.find("EAFNOSUPPORT") != std::string::npos) {
    EXPECT_NE(reason.find("Bluetooth is not available on this machine"), std::string::npos);
  }
  EXPECT_NE(log.text().find("giving up"), std::string::npos);
  std::atomic<bool> stopped = false;
  tcp_session.stop([&] { stopped = true; });
  wait_until([&] { return stopped.load(); }, 2000);
  fake.stop();
}

}  // namespace
}  // namespace teamd::nxt
