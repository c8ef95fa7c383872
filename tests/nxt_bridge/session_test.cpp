// RobotSession against the fake NXT over real loopback TCP (and in-process links), both
// profiles: every message kind, commands and outcomes, link state.
#include <gtest/gtest.h>

#include "fake/fake_nxt.h"
#include "sanitizer_pace.h"
#include "session/robot_session.h"
#include "test_loop.h"

namespace teamd::nxt {
namespace {

using testing::Loop;
using testing::Recorder;
using testing::wait_until;

struct Rig {
  explicit Rig(double speed) : clock(teamd::testing::paced_speed(speed)) {}
  Loop loop;
  teamd::Clock clock;
  Recorder rec;
  std::unique_ptr<FakeNxt> fake;
  std::unique_ptr<RobotSession> session;

  void start(FakeOptions f, const std::string& listen, ProfileKind profile) {
    fake = std::make_unique<FakeNxt>(loop.io, clock, f);
    auto url = fake->listen(listen);
    ASSERT_TRUE(url) << url.error().describe();
    SessionOptions o;
    o.name = f.name;
    o.url = *url;
    o.profile = profile;
    o.seed = 3;
    // At 60x a 4 s heartbeat timeout is 67 ms of real time, which a loaded CI machine can
    // stall for; 20 s still drops a link without heartbeats well inside the search.
    o.heartbeat_timeout_ms = 20000;
    session = std::make_unique<RobotSession>(loop.io, clock, o);
    rec.attach(*session);
    session->start();
  }
  ~Rig() {
    if (session) {
      std::atomic<bool> stopped = false;
      session->stop([&] { stopped = true; });
      wait_until([&] { return stopped.load(); }, 2000);
    }
    if (fake) fake->stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
};

FakeOptions robot(RobotRole role, std::string name, ProfileKind profile) {
  FakeOptions f;
  f.role = role;
  f.name = std::move(name);
  f.profile = profile;
  f.seed = 7;
  return f;
}

class TeamdOverLinks : public ::testing::TestWithParam<std::string> {};

TEST_P(TeamdOverLinks, TheRescuerReportsEveryEventKindAndItsSearchCompletes) {
  Rig rig(60);
  rig.start(robot(RobotRole::rescuer, "Rescuer", ProfileKind::teamd), GetParam(),
            ProfileKind::teamd);
  ASSERT_TRUE(wait_until([&] { return rig.rec.link_count(LinkState::connected) == 1; }));
  EXPECT_EQ(rig.rec.count<Hello>(), 1u);
  const auto search =
      rig.session->command(Command::simple(CommandKind::start_search), rig.rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rig.rec.outcome_of(search).has_value(); }));
  EXPECT_TRUE(rig.rec.outcome_of(search)->ok);
  EXPECT_EQ(rig.rec.count<Found>(), 4u);
  EXPECT_EQ(rig.rec.count<SearchEnd>(), 1u);
  EXPECT_GE(rig.rec.count<Obstacle>(), 1u);
  EXPECT_GE(rig.rec.count<Pose>(), 10u);
  EXPECT_GE(rig.rec.count<Battery>(), 1u);
  {
    std::lock_guard lock(rig.rec.mutex);
    std::vector<std::string> colours;
    for (const auto& e : rig.rec.events) {
      if (auto* f = std::get_if<Found>(&e)) colours.push_back(f->colour);
    }
    EXPECT_EQ(colours, (std::vector<std::string>{"Red", "Navy", "Red", "Green"}));
  }
  // The operator removes a discharged patient's sheet.
  const auto remove = rig.session->command(Command::remove_sheet(1), rig.rec.outcome());
  const auto missing = rig.session->command(Command::remove_sheet(9), rig.rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rig.rec.outcome_count() == 3; }));
  EXPECT_TRUE(rig.rec.outcome_of(remove)->ok);
  EXPECT_FALSE(rig.rec.outcome_of(missing)->ok);
  EXPECT_EQ(rig.rec.outcome_of(missing)->reason, "no sheet with key 9");
  EXPECT_EQ(rig.session->stats().disconnects, 0u) << "the heartbeat kept the link";
  EXPECT_EQ(rig.session->stats().bad_inputs, 0u);
}

TEST_P(TeamdOverLinks, TheDoctorGoesAttendsBeepsAndStops) {
  Rig rig(60);
  rig.start(robot(RobotRole::doctor, "Doctor1", ProfileKind::teamd), GetParam(),
            ProfileKind::teamd);
  const auto go = rig.session->command(Command::go_to(60, 100), rig.rec.outcome());
  const auto attend = rig.session->command(Command::attend(2000), rig.rec.outcome());
  const auto beep = rig.session->command(Command::simple(CommandKind::beep), rig.rec.outcome());
  const auto search =
      rig.session->command(Command::simple(CommandKind::start_search), rig.rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rig.rec.outcome_count() == 4; }));
  EXPECT_TRUE(rig.rec.outcome_of(go)->ok);
  EXPECT_TRUE(rig.rec.outcome_of(attend)->ok);
  EXPECT_TRUE(rig.rec.outcome_of(beep)->ok);
  EXPECT_FALSE(rig.rec.outcome_of(search)->ok);
  const auto snap = rig.fake->snapshot();
  EXPECT_NEAR(snap.truth.x, 60, 3);
  EXPECT_NEAR(snap.truth.y, 100, 3);
  EXPECT_EQ(snap.beeps, 2u);
  // STOP fails what is under way and queued.
  const auto far = rig.session->command(Command::go_to(170, 200), rig.rec.outcome());
  const auto queued = rig.session->command(Command::simple(CommandKind::beep), rig.rec.outcome());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto stop = rig.session->command(Command::simple(CommandKind::stop), rig.rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rig.rec.outcome_count() == 7; }));
  EXPECT_FALSE(rig.rec.outcome_of(far)->ok);
  EXPECT_EQ(rig.rec.outcome_of(far)->reason, "stopped");
  EXPECT_FALSE(rig.rec.outcome_of(queued)->ok);
  EXPECT_TRUE(rig.rec.outcome_of(stop)->ok);
  for (const auto& [id, n] : rig.fake->snapshot().executions) EXPECT_EQ(n, 1) << id;
}

INSTANTIATE_TEST_SUITE_P(Links, TeamdOverLinks,
                         ::testing::Values("tcp://127.0.0.1:0", "mem://session-test"),
                         [](const auto& info) {
                           return info.param.starts_with("tcp") ? "Tcp" : "InProcess";
                         });

TEST(LegacyProfile, ARescuerStillRunningThe2012ProgramReportsRedAndNavyThenEnd) {
  Rig rig(60);
  rig.start(robot(RobotRole::rescuer, "Rescuer", ProfileKind::legacy), "tcp://127.0.0.1:0",
            ProfileKind::legacy);
  const auto search =
      rig.session->command(Command::simple(CommandKind::start_search), rig.rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rig.rec.count<SearchEnd>() == 1; }));
  EXPECT_TRUE(rig.rec.outcome_of(search)->ok) << "legacy rescuers tour by themselves";
  EXPECT_EQ(rig.rec.count<Found>(), 3u) << "2 Red + 1 Navy; the 2012 robot ignores Green";
  EXPECT_EQ(rig.rec.count<Hello>(), 0u);
  EXPECT_EQ(rig.rec.count<Pose>(), 0u);
  std::lock_guard lock(rig.rec.mutex);
  auto* first = std::get_if<Found>(&rig.rec.events.front());
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->key, 1);
  EXPECT_EQ(first->colour, "Red");
}

TEST(LegacyProfile, ADoctorsDoneCompletesTheOldestGotoAndMissingCommandsFailClearly) {
  Rig rig(100);
  rig.start(robot(RobotRole::doctor, "Doctor1", ProfileKind::legacy), "tcp://127.0.0.1:0",
            ProfileKind::legacy);
  const auto a = rig.session->command(Command::go_to(60, 100, 1, "Red"), rig.rec.outcome());
  const auto attend = rig.session->command(Command::attend(8000), rig.rec.outcome());
  const auto b = rig.session->command(Command::go_to(60, 60, 2, "Navy"), rig.rec.outcome());
  const auto beep = rig.session->command(Command::simple(CommandKind::beep), rig.rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rig.rec.outcome_count() == 4; }));
  EXPECT_TRUE(rig.rec.outcome_of(a)->ok);
  EXPECT_TRUE(rig.rec.outcome_of(attend)->ok);
  EXPECT_TRUE(rig.rec.outcome_of(b)->ok);
  EXPECT_FALSE(rig.rec.outcome_of(beep)->ok);
  EXPECT_NE(rig.rec.outcome_of(beep)->reason.find("legacy"), std::string::npos);
  EXPECT_EQ(rig.fake->snapshot().legacy_done_sent, 2u);
  EXPECT_NEAR(rig.fake->snapshot().truth.y, 60, 3);
}

TEST(Session, CommandsWaitForARobotThatIsNotThereYet) {
  Loop loop;
  teamd::Clock clock(100);
  Recorder rec;
  SessionOptions o;
  o.name = "Doctor2";
  o.url = "mem://late-doctor";
  auto session = std::make_unique<RobotSession>(loop.io, clock, o);
  rec.attach(*session);
  session->start();
  const auto beep = session->command(Command::simple(CommandKind::beep), rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rec.link_count(LinkState::connect_failed) >= 2; }));
  FakeNxt fake(loop.io, clock, robot(RobotRole::doctor, "Doctor2", ProfileKind::teamd));
  ASSERT_TRUE(fake.listen("mem://late-doctor"));
  ASSERT_TRUE(wait_until([&] { return rec.outcome_of(beep).has_value(); }));
  EXPECT_TRUE(rec.outcome_of(beep)->ok);
  std::atomic<bool> stopped = false;
  session->stop([&] { stopped = true; });
  ASSERT_TRUE(wait_until([&] { return stopped.load(); }));
  fake.stop();
}

TEST(Session, StoppingFailsWhatIsOutstandingAndRefusesNewCommands) {
  Loop loop;
  teamd::Clock clock(1);
  Recorder rec;
  SessionOptions o;
  o.name = "Nobody";
  o.url = "mem://nobody-listens";
  RobotSession session(loop.io, clock, o);
  session.start();
  const auto a = session.command(Command::simple(CommandKind::beep), rec.outcome());
  std::atomic<bool> stopped = false;
  session.stop([&] { stopped = true; });
  ASSERT_TRUE(wait_until([&] { return stopped.load(); }));
  const auto b = session.command(Command::simple(CommandKind::beep), rec.outcome());
  ASSERT_TRUE(wait_until([&] { return rec.outcome_count() == 2; }));
  EXPECT_EQ(rec.outcome_of(a)->reason, "session stopped");
  EXPECT_EQ(rec.outcome_of(b)->reason, "session stopped");
}

}  // namespace
}  // namespace teamd::nxt
