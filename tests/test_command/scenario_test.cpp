// `teamd test` scenarios of a whole project (@[test, mas2j("p.mas2j")]): the project's agents
// run beside the test agent with their initial goals, a project agent's .stopMAS reaches the
// test as mas_stopped(Agent, Status) instead of ending the run, and the agents can be asked
// for their final beliefs; plus where a failure in a helper plan is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "interpreter/agent_fixture.h"

namespace teamd {
namespace {

using testing::run_teamd;
using testing::TempDir;

testing::ProcessResult scenario_teamd_test(std::vector<std::string> args,
                                           const std::string& cwd = "") {
  args.insert(args.begin(), "test");
  return run_teamd(args, -1, SIGTERM, 60000, cwd);
}

bool scenario_has_line(const std::string& out, const std::string& pattern) {
  return std::regex_search(out, std::regex("(^|\n)" + pattern + "(\n|$)"));
}

TEST(TeamdTestScenario, TheProjectRunsAndItsStopMasReachesTheTest) {
  TempDir dir;
  dir.write("proj.mas2j",
            "MAS proj { agents: worker; helper worker.asl [beliefs=\"extra(7)\"]; }\n");
  dir.write("worker.asl",
            "!go.\n"
            "+!go : .my_name(worker) <- .wait(100); +done(42); .stopMAS(50, 3).\n"
            "+!go.\n");
  const std::string test =
      dir.write("scen_test.asl",
                "{ include(\"test_assert.asl\") }\n"
                "@[test, mas2j(\"proj.mas2j\"), timeout(10000)]\n"
                "+!test_final_beliefs <-\n"
                "    .wait(mas_stopped(worker, S));\n"
                "    !assert_equals(3, S);\n"
                "    .send(worker, askOne, done(X), done(X));\n"
                "    !assert_equals(42, X);\n"
                "    .send(helper, askOne, extra(E), extra(E));\n"
                "    !assert_equals(7, E).\n"
                "@[test, timeout(3000)]\n"
                "+!test_without_the_project <- .all_names(Ns); !assert_equals([scen_test], Ns).\n");
  auto r = scenario_teamd_test({test});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(scenario_has_line(r.out, "2 passed, 0 failed")) << r.out;
}

// Below --speed 1 a test's time limit is mission time: 700 mission ms at speed 0.5 take 1.4 s
// of real time, within timeout(1000) (real time would end it at 1 s); 1300 still do not fit.
TEST(TeamdTestScenario, ATimeoutIsMissionTimeWhenTheMissionRunsSlowerThanRealTime) {
  TempDir dir;
  const std::string file = dir.write("slow_test.asl",
                                     "@[test, timeout(1000)] +!test_fits <- .wait(700).\n"
                                     "@[test, timeout(1000)] +!test_too_long <- .wait(1300).\n");
  auto r = scenario_teamd_test({"--speed", "0.5", file});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(scenario_has_line(r.out, "PASS [^\n]*test_fits \\(.*")) << r.out;
  EXPECT_TRUE(scenario_has_line(r.out, "FAIL [^\n]*test_too_long: timed out after 1000 ms"))
      << r.out;
  EXPECT_TRUE(scenario_has_line(r.out, "1 passed, 1 failed")) << r.out;
}

TEST(TeamdTestScenario, AProjectThatDoesNotLoadFailsItsTest) {
  TempDir dir;
  const std::string test = dir.write("bad_test.asl",
                                     "@[test, mas2j(\"nowhere.mas2j\")] +!test_missing <- true.\n"
                                     "@[test] +!test_fine <- true.\n");
  auto r = scenario_teamd_test({test});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(scenario_has_line(r.out, "FAIL [^\n]*test_missing: mas2j: .*")) << r.out;
  EXPECT_TRUE(scenario_has_line(r.out, "1 passed, 1 failed")) << r.out;
}

// A failed assertion in a helper plan of a test file given by a relative path with a folder
// names that path once (it was sub/sub/t.asl).
TEST(TeamdTestScenario, AFailureInAHelperPlanNamesTheFileOnce) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "sub");
  dir.write("sub/t.asl",
            "{ include(\"test_assert.asl\") }\n"
            "+!check(X) <-\n"
            "    !assert_equals(1, X).\n"
            "@[test] +!test_helper <- !check(2).\n");
  auto r = scenario_teamd_test({"sub/t.asl"}, dir.path().string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(
      scenario_has_line(r.out, "FAIL sub/t.asl:3 test_helper: assert_equals: expected 1 but got 2"))
      << r.out;
}

}  // namespace
}  // namespace teamd
