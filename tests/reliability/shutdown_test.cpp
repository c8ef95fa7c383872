// Shutdown mid-mission: the real teamd binary runs the rescue mission against three fake-nxt
// processes over loopback TCP; SIGINT or SIGTERM while the doctors drive closes every robot
// link the LeJOS way (flush, 00 00: each fake logs "end of stream from the PC"), leaves the
// output whole and exits with 130 or 143 within 2 seconds; each robot is halted first.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <string>

#include "process_fixture.h"

namespace teamd::reliability {
namespace {

struct SignalCase {
  int signal;
  int status;
  const char* name;
};

class ShutdownDuringAMission : public ::testing::TestWithParam<SignalCase> {};

TEST_P(ShutdownDuringAMission,
       closes_every_robot_link_politely_flushes_and_exits_within_two_seconds) {
  if (std::string(FAKE_NXT_BINARY).empty()) GTEST_SKIP() << "no fake-nxt binary";
  FakeNxtProcess rescuer("rescuer", "Rescuer", "10"), doctor1("doctor", "Doctor1", "10"),
      doctor2("doctor", "Doctor2", "10");
  ASSERT_FALSE(rescuer.url.empty()) << describe(rescuer.child, "fake Rescuer");
  ASSERT_FALSE(doctor1.url.empty()) << describe(doctor1.child, "fake Doctor1");
  ASSERT_FALSE(doctor2.url.empty()) << describe(doctor2.child, "fake Doctor2");
  MissionDir mission;
  const std::string mas2j = mission.rescue_over_tcp(rescuer.url, doctor1.url, doctor2.url);
  ChildProcess teamd(teamd_args({mas2j, "--speed", "10", "--max-time", "120"}));

  // Mid-mission: a doctor has been sent to a patient (its robot is driving) and the rescuer
  // is still searching.
  ASSERT_TRUE(teamd.wait_for("] ASSIGNED injured 1 ", 60000)) << describe(teamd);
  ASSERT_EQ(teamd.out().find("search over"), std::string::npos) << describe(teamd);
  const std::string before = teamd.out();

  const auto t0 = std::chrono::steady_clock::now();
  teamd.kill(GetParam().signal);
  const auto status = teamd.wait_exit(10000);
  const auto took = std::chrono::steady_clock::now() - t0;
  ASSERT_TRUE(status) << "teamd still running 10 s after the signal\n" << describe(teamd);
  EXPECT_EQ(*status, GetParam().status) << describe(teamd);
  EXPECT_LT(took, std::chrono::milliseconds(2000))
      << std::chrono::duration_cast<std::chrono::milliseconds>(took).count() << " ms\n"
      << describe(teamd);

  // Each robot saw the polite close (00 00), not a reset or an end of file.
  for (auto* fake : {&rescuer, &doctor1, &doctor2}) {
    EXPECT_TRUE(fake->child.wait_for_any("link dropped: end of stream from the PC", 3000))
        << describe(fake->child, "fake-nxt") << describe(teamd);
  }
  EXPECT_EQ(teamd.err().find("did not close within"), std::string::npos) << describe(teamd);

  // The output is whole: everything seen before the signal, and only complete lines.
  wait_for_end_of_output(teamd);
  const std::string after = teamd.out();
  EXPECT_EQ(after.compare(0, before.size(), before), 0) << describe(teamd);
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(after.back(), '\n') << describe(teamd);
  const std::string err = teamd.err();
  EXPECT_TRUE(err.empty() || err.back() == '\n') << describe(teamd);
  // Each connected robot was logged: the log lines written before the signal are there.
  for (const char* robot : {"Rescuer", "Doctor1", "Doctor2"})
    EXPECT_NE(err.find(std::string("nxt ") + robot + ": connected (tcp://127.0.0.1:"),
              std::string::npos)
        << describe(teamd);
  // Issue 14: every robot was told to stop its motors (HALT) before its link closed; the
  // driving doctor and the touring rescuer went on by themselves before.
  for (auto* fake : {&rescuer, &doctor1, &doctor2}) {
    fake->child.kill(SIGTERM);
    ASSERT_TRUE(fake->child.wait_exit(5000)) << describe(fake->child, "fake-nxt");
    wait_for_end_of_output(fake->child);
    EXPECT_NE(fake->child.out().find(" halts=1 "), std::string::npos)
        << describe(fake->child, "fake-nxt");
  }
}

INSTANTIATE_TEST_SUITE_P(Signals, ShutdownDuringAMission,
                         ::testing::Values(SignalCase{SIGINT, 130, "SIGINT"},
                                           SignalCase{SIGTERM, 143, "SIGTERM"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace teamd::reliability
