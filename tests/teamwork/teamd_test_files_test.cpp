// The teamwork library's tests written in `teamd test` form (tests/teamwork/asl: cover and
// missing; tests/teamwork/projects/boxes: counts and item deadlines; heavy: synchronised joint
// performs; the rescue's formation, recognition and scenarios with faults at mission times and
// message faults; the three-role chain's and the minesweepers' scenarios), run through the real
// binary: every test passes.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "interpreter/agent_fixture.h"
#include "sanitizer_pace.h"

namespace teamd {
namespace {

using testing::run_teamd;

// Each at the real-time speed of this build (sanitizer_pace.h): the scenarios' deadlines,
// waits and .nano_time spans are mission time, the same on a slow build (an emulator, a
// sanitizer), where only their real time grows; so does the run's real-time limit.
testing::ProcessResult teamwork_teamd_test(std::vector<std::string> args) {
  args.insert(args.begin(), {"test", "--speed", teamd::testing::real_time_speed_arg()});
  return run_teamd(args, -1, SIGTERM, teamd::testing::real_time_limit_ms(240000));
}

std::string teamwork_source(const char* path) { return std::string(TEAMD_SOURCE_DIR) + "/" + path; }

bool has_teamd_totals(const std::string& out, const std::string& totals) {
  return std::regex_search(out, std::regex("(^|\n)" + totals + "\n"));
}

TEST(TeamworkTeamdTests, CoverMissingCountsAndItemDeadlines) {
  auto r = teamwork_teamd_test(
      {teamwork_source("tests/teamwork/asl"), teamwork_source("tests/teamwork/projects/boxes")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "16 passed, 0 failed")) << r.out;
}

TEST(TeamworkTeamdTests, RescueScenariosWithFaultsAtMissionTimes) {
  auto r =
      teamwork_teamd_test({teamwork_source("tests/teamwork/projects/rescue/scenario_test.asl")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "8 passed, 0 failed")) << r.out;
}

// Synchronised joint performs: the two lifters of a box lift it together, the carry waits for
// both, a share failed or a lifter lost halfway stops the partner and both lift again.
TEST(TeamworkTeamdTests, SynchronisedJointPerforms) {
  auto r = teamwork_teamd_test({teamwork_source("tests/teamwork/projects/heavy")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "4 passed, 0 failed")) << r.out;
}

// The three-role team of the property tests: message faults, a fixer lost, the checker lost.
TEST(TeamworkTeamdTests, ChainScenarios) {
  auto r =
      teamwork_teamd_test({teamwork_source("tests/teamwork/projects/property/chain_test.asl")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "3 passed, 0 failed")) << r.out;
}

// Scenarios of the projects themselves (@[test, mas2j(...)]): chain.mas2j as `teamd chain.mas2j`
// runs it, with faults at mission times; agents/rescue.mas2j on fake NXTs, a doctor lost.
TEST(TeamworkTeamdTests, ChainProjectScenarios) {
  auto r = teamwork_teamd_test(
      {teamwork_source("tests/teamwork/projects/property/chain_project_test.asl")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "4 passed, 0 failed")) << r.out;
}

TEST(TeamworkTeamdTests, RescueProjectScenariosOnFakeNxts) {
  auto r = teamwork_teamd_test(
      {teamwork_source("tests/teamwork/projects/rescue/rescue_project_test.asl")});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "2 passed, 0 failed")) << r.out;
}

// The minesweepers example: its folder on the library path (TEAMD_PATH), as its test says.
TEST(TeamworkTeamdTests, MinesweepersScenarios) {
  const char* before = std::getenv("TEAMD_PATH");
  const std::string saved = before ? before : "";
  ::setenv("TEAMD_PATH", teamwork_source("examples/minesweepers").c_str(), 1);
  auto r = teamwork_teamd_test({teamwork_source("tests/teamwork/projects/minesweepers")});
  if (before)
    ::setenv("TEAMD_PATH", saved.c_str(), 1);
  else
    ::unsetenv("TEAMD_PATH");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "3 passed, 0 failed")) << r.out;
}

// --message-faults for every test of the run: formation and recognition still pass.
TEST(TeamworkTeamdTests, RescueFormationUnderMessageFaults) {
  auto r =
      teamwork_teamd_test({teamwork_source("tests/teamwork/projects/rescue/formation_test.asl"),
                           teamwork_source("tests/teamwork/projects/rescue/alone_test.asl"),
                           "--message-faults", "delay=0-40,reorder=0.2,dup=0.1,seed=4"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_teamd_totals(r.out, "3 passed, 0 failed")) << r.out;
}

// A test's message_faults annotation is read: a bad one fails that test, not the others.
TEST(TeamworkTeamdTests, ABadMessageFaultsAnnotationFailsItsTest) {
  testing::TempDir dir;
  const std::string file =
      dir.write("faults.asl",
                "@[test, message_faults(\"delay=oops\")] +!test_bad <- true.\n"
                "@[test, message_faults(\"delay=0-5\")] +!test_good <- true.\n");
  auto r = teamwork_teamd_test({file});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("FAIL [^\n]*test_bad: message_faults: ")))
      << r.out;
  EXPECT_TRUE(has_teamd_totals(r.out, "1 passed, 1 failed")) << r.out;
  auto bad = teamwork_teamd_test({file, "--message-faults", "drop=2"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
}

}  // namespace
}  // namespace teamd
