// Goal failure as Jason handles it: the nearest -!g plan runs with the error annotations
// of the failed step; an unhandled failure prints Jason's message and drops only the
// failing intention.
#include <gtest/gtest.h>

#include <stdexcept>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::AgentSource;
using testing::run_agents;
using testing::run_program;
using testing::RunOptions;
using Lines = std::vector<std::string>;

// The error(E) annotation the -!g plan of `body` receives.
std::string error_of(const std::string& body, const std::string& extra = "") {
  auto run = run_program("!g.\n+!g <- " + body + ".\n" + extra + "\n-!g[error(E)] <- .print(E).\n");
  auto lines = run.lines_of("ag");
  return lines.empty() ? "<nothing printed>" : lines.back();
}

TEST(Failure, EachKindOfFailedStepGivesJasonsErrorAnnotation) {
  struct Case {
    std::string body, extra, error;
  };
  const std::vector<Case> cases = {
      {".fail", "", "ia_failed"},
      {"?nothing(_)", "", "test_goal_failed"},
      {"X = 1; X > 2", "", "constraint_failed"},
      {"!missing", "", "no_relevant"},
      {"!guarded", "+!guarded : false <- true.", "no_applicable"},
      {"no_such_action", "", "action_failed"},
      {".send(nobody, tell, hi)", "", "receiver_not_found"},
      {".wait(false, 20)", "", "wait_timeout"},
  };
  for (const Case& c : cases) EXPECT_EQ(error_of(c.body, c.extra), c.error) << c.body;
}

TEST(Failure, AFailurePlanReceivesTheMessageCodeAndSourceLineOfTheFailedStep) {
  auto run = run_program(R"(!g.
+!g <- .print(start);
       X = 1;
       X > 2.
-!g[error(E), error_msg(M), code(C), code_line(L), code_src(S)]
   <- .print(E); .print(M); .print(C); .print(L); .print(S).
)");
  const Lines lines = run.lines_of("ag");
  ASSERT_EQ(lines.size(), 6u) << run.output();
  EXPECT_EQ(lines[1], "constraint_failed");
  EXPECT_NE(lines[2].find("Constraint"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find(">"), std::string::npos) << lines[3];
  EXPECT_EQ(lines[4], "4");
  EXPECT_NE(lines[5].find("ag.asl"), std::string::npos) << lines[5];
}

TEST(Failure, AFailedTestGoalSaysWhatFailedToTest) {
  auto run = run_program(R"(
    !g.
    +!g <- ?colour(sky, C).
    -!g[error_msg(M)] <- .print(M).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"Failed to test 'colour(sky,C)'"})) << run.output();
}

TEST(Failure, TheGoalWithoutAPlanIsTheCodeOfANoRelevantFailure) {
  auto run = run_program(R"(
    !g.
    -!g[error(no_relevant), error_msg(M)] <- .print(M).
  )");
  EXPECT_EQ(run.lines_of("ag"),
            (Lines{"Found a goal for which there is no relevant plan: +!g[source(self)]"}));
}

TEST(Failure, AFailedActionCarriesTheEnvironmentsReason) {
  auto run = run_program(R"(
    !g.
    +!g <- jump.
    -!g[error(action_failed), error_msg(M), code(C)] <- .print(C).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"jump"}));
}

TEST(Failure, AfterTheFailurePlanTheCallerGoesOn) {
  auto run = run_program(R"(
    !top.
    +!top <- !g(X); .print(after(X)).
    +!g(_) <- .fail.
    -!g(Y) <- .print(recovering); Y = 7.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"recovering", "after(7)"}));
}

TEST(Failure, TheNearestGoalWithAFailurePlanHandlesADeepFailure) {
  auto run = run_program(R"(
    !top.
    +!top <- !a; .print(after_a).
    +!a <- !b; .print(never_a).
    +!b <- !c; .print(never_b).
    +!c <- .fail.
    -!a <- .print(a_recovered).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"a_recovered", "after_a"}));
}

TEST(Failure, AFailureInsideAFailurePlanIsHandledBelowTheGoal) {
  auto run = run_program(R"(
    !top.
    +!top <- !g; .print(never_top).
    +!g <- .fail.
    -!g <- .print(handling_g); .fail.
    -!top <- .print(top_recovered).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"handling_g", "top_recovered"}));
}

TEST(Failure, AFailurePlanIsNotRetriedForItsOwnFailure) {
  auto run = run_program(R"(
    !g.
    +!g <- .fail.
    -!g <- .print(once); .fail.
  )");
  const Lines lines = run.lines_of("ag");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "once");
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "once"), 1);
}

TEST(Failure, AnUnhandledFailurePrintsJasonsMessageAndDropsOnlyThatIntention) {
  auto run = run_program(R"(
    !a.
    !b.
    +!a <- .print(a1); .fail; .print(a2).
    +!b <- .print(b1); .print(b2); .print(b3).
  )");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.printed_containing("[ag] No failure event was generated for +!a["))
      << run.output();
  EXPECT_TRUE(run.printed("[ag] b3")) << run.output();
  EXPECT_FALSE(run.printed("[ag] a2"));
  EXPECT_TRUE(run.runtime->find_agent("ag")->intentions().empty());
}

TEST(Failure, AGoalWithNoPlanAndNoFailurePlanPrintsBothOfJasonsWarnings) {
  auto run = run_program("!g.\n");
  EXPECT_EQ(run.lines(),
            (Lines{"[ag] No fail event was generated for +!g[source(self)]",
                   "[ag] Found a goal for which there is no relevant plan: +!g[source(self)]"}));
}

TEST(Failure, FailGoalRunsTheFailurePlanAndTheCallerGoesOn) {
  auto run = run_program(R"(
    !start.
    !stopper.
    +!start <- !work; .print(after_work).
    +!work <- .wait(200); .print(never).
    -!work <- .print(work_failed).
    +!stopper <- .wait(20); .fail_goal(work).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"work_failed", "after_work"}));
}

TEST(Failure, AnExceptionInACppInternalActionFailsOnlyThatStep) {
  RunOptions options;
  options.setup = [](Runtime& runtime) {
    runtime.internal_actions().add("test.explode",
                                   [](IaCall&) -> IaResult { throw std::runtime_error("boom"); });
  };
  auto run = run_agents(
      {AgentSource{
           "bad",
           "!g.\n+!g <- test.explode.\n-!g[error(E)] <- .print(E).\n!h.\n+!h <- test.explode.\n"},
       AgentSource{"good", "!g.\n+!g <- .wait(30); .print(still_here).\n"}},
      options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.printed("[bad] unknown")) << run.output();
  EXPECT_TRUE(run.printed_containing("boom")) << run.output();
  EXPECT_TRUE(run.printed("[good] still_here")) << run.output();
}

}  // namespace
}  // namespace teamd
