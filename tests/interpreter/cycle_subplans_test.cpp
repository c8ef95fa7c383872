// Jason 3's goal conditions and sub-plans in the reasoning cycle (ClrSatInt, the scoped
// search for plans, e-plan branches, .done), with the output Jason 3.3.2 gives for the
// same programs (tests/jason/goal_conditions and sub_plans are whole programs).
#include <gtest/gtest.h>

#include <algorithm>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_agents;
using testing::run_program;
using testing::RunResult;
using Lines = std::vector<std::string>;

TEST(GoalCondition, ABodyThatEndsFirstWaitsForTheCondition) {
  EXPECT_EQ(run_program("!main.\n+!main <- !h; .print(\"after h\").\n"
                        "+!h <: ok <- .print(\"h body\").\n"
                        "!later.\n+!later <- .wait(50); .print(setting); +ok.\n")
                .lines_of("ag"),
            (Lines{"h body", "setting", "after h"}));
}

TEST(GoalCondition, TheConditionEndsTheGoalWhileItsBodyStillRuns) {
  EXPECT_EQ(run_program("!main.\n+!main <- !h; .print(\"after h\").\n"
                        "+!h <: ok <- .print(\"h body\"); .wait(300); .print(never).\n"
                        "!later.\n+!later <- .wait(50); +ok.\n")
                .lines_of("ag"),
            (Lines{"h body", "after h"}));
}

TEST(GoalCondition, IsTestedWithTheBindingsOfThePlanWhenChosen) {
  EXPECT_EQ(run_program("!main.\n+!main <- !h(2); .print(\"after h\").\n"
                        "+!h(N) : M = N + 1 <: count(M) <- .print(waiting, M).\n"
                        "!later.\n+!later <- .wait(20); +count(2); .wait(20); +count(3).\n")
                .lines_of("ag"),
            (Lines{"waiting3", "after h"}));
}

TEST(GoalCondition, DoneEndsAFalseConditionGoal) {
  EXPECT_EQ(run_program("!main.\n+!main <- !h2; .print(\"after h2\").\n"
                        "+!h2 <: false <- .print(\"h2 body\"); .done; .print(\"after done\").\n")
                .lines_of("ag"),
            (Lines{"h2 body", "after h2"}));
}

TEST(SubPlans, AreFoundForTheEventsOfTheirPlanAndSeeItsVariables) {
  EXPECT_EQ(run_program("!g(1).\n"
                        "+!g(N) <- !step(a); +stop; .print(end, N).\n"
                        "{\n"
                        "  +!step(X) <- .print(step, X, N).\n"
                        "  +stop <- .print(\"stop seen in g\", N).\n"
                        "}\n")
                .lines_of("ag"),
            (Lines{"stepa1", "stop seen in g1", "end1"}));
}

TEST(SubPlans, AreNotRelevantOutsideTheirPlan) {
  const RunResult result =
      run_program("!g.\n+!g <- .print(g). { +!inner <- .print(inner). }\n!h.\n+!h <- !inner.\n");
  const Lines lines = result.lines_of("ag");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "g");
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "inner"), 0);
}

TEST(SubPlans, NestedOnesSeeEveryEnclosingPlan) {
  EXPECT_EQ(run_program(
                "!a(1).\n+!a(X) <- !b(2). {\n  +!b(Y) <- !c. {\n    +!c <- .print(X, Y).\n  }\n}\n")
                .lines_of("ag"),
            (Lines{"12"}));
}

TEST(SubPlans, ASubPlanComesBeforeTheAgentsPlan) {
  EXPECT_EQ(
      run_program(
          "!g.\n+!g <- !s. { +!s <- .print(inner). }\n+!s <- .print(outer).\n!h.\n+!h <- !s.\n")
          .lines_of("ag"),
      (Lines{"inner", "outer"}));
}

// An external belief event with an applicable sub-plan of a running plan: Jason runs the
// sub-plan in a branch of that intention (e-plan); .done there achieves the goal.
TEST(SubPlans, AnExternalEventRunsTheSubPlanInABranch) {
  EXPECT_EQ(
      run_agents(
          {{"a",
            "!g(1).\n+!g(N) <: false <- .print(\"start \", N); .wait(1000); .print(\"g waited\").\n"
            "{\n   +tick(X) : X > 5 <- .print(\"tick in g \", X, \" N=\", N); .done.\n"
            "   +tick(X) <- .print(\"small tick \", X, \" N=\", N).\n}\n"
            "+!after <- .wait(700); .print(\"end\").\n!after.\n"},
           {"b",
            "!s.\n+!s <- .wait(100); .send(a, tell, tick(5)); .wait(100); .send(a, tell, "
            "tick(7)).\n"}})
          .lines_of("a"),
      (Lines{"start 1", "small tick 5 N=1", "tick in g 7 N=1", "end"}));
}

TEST(SubPlans, AFailurePlanAmongTheSubPlansHandlesTheFailure) {
  EXPECT_EQ(run_program("!g.\n+!g <- !s; .print(after_s).\n{\n  +!s <- .fail.\n  -!s <- "
                        ".print(handled_in_scope).\n}\n")
                .lines_of("ag"),
            (Lines{"handled_in_scope", "after_s"}));
}

TEST(RegisterFunction, ARuleIsAnArithmeticFunction) {
  EXPECT_EQ(run_program("{ register_function(\"my.twice\", 1, \"twice\") }\n"
                        "twice(X, Y) :- Y = X * 2.\n"
                        "!g.\n+!g <- X = my.twice(4) + 1; .print(X); ?v(my.twice(5)).\n"
                        "v(10).\n")
                .lines_of("ag"),
            (Lines{"9"}));
}

// As in Jason, a call with no solution does not fail the step: the expression stays
// unevaluated (Jason prints it as jason.functions.RuleToFunction_{r}(2), teamd as written).
TEST(RegisterFunction, NoSolutionLeavesTheExpressionUnevaluated) {
  EXPECT_EQ(run_program("{ register_function(\"my.f\", 1, \"r\") }\nr(1, 5).\n!g.\n"
                        "+!g <- X = my.f(2); .print(X).\n-!g <- .print(failed).\n")
                .lines_of("ag"),
            (Lines{"my.f(2)"}));
}

}  // namespace
}  // namespace teamd
