// Goal-state triggers (`^!g[state(S)]`) and `[hard_deadline(Ms)]`, as Jason 3.3.2 runs
// them (tests/jason/l_goalstates and l_deadline are whole programs checked against Jason).
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using Lines = std::vector<std::string>;

Lines run_goal_states(const std::string& asl) { return run_program(asl).lines_of("ag"); }

Lines sorted(Lines lines) {
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(GoalStates, AnAchievedGoalGivesAchievedThenFinished) {
  EXPECT_EQ(run_goal_states("!g.\n+!g <- .print(g).\n^!g[state(achieved)] <- .print(achieved).\n"
                            "^!g[state(finished)] <- .print(finished).\n"),
            (Lines{"g", "achieved", "finished"}));
}

TEST(GoalStates, EveryStateOfASimpleGoal) {
  EXPECT_EQ(run_goal_states("!g.\n+!g <- .print(g).\n^!G[state(S)] <- .print(G, \" \", S).\n"),
            (Lines{"g pending", "g", "g executing", "g achieved", "g finished"}));
}

TEST(GoalStates, AFailureWithoutAPlanFailsAndFinishesEveryGoalOfTheIntention) {
  const Lines lines = run_goal_states(
      "!a.\n+!a <- !b.\n+!b <- .fail.\n"
      "^!G[state(S)[reason(R)]] : S == failed | S == finished <- .print(G, \" \", S, \" \", R).\n");
  Lines states;
  std::copy_if(lines.begin(), lines.end(), std::back_inserter(states),
               [](const std::string& l) { return l.rfind("a ", 0) == 0 || l.rfind("b ", 0) == 0; });
  EXPECT_EQ(states, (Lines{"b failed ia_failed", "b finished ", "a failed ", "a finished "}));
}

TEST(GoalStates, AFailurePlanMakesTheGoalExecuteAgain) {
  EXPECT_EQ(sorted(run_goal_states(
                "!f.\n+!f <- .fail.\n-!f <- .print(handled).\n"
                "^!f[state(executing)[reason(R)]] <- .print(executing, \" '\", R, \"'\").\n")),
            sorted(Lines{"executing ''", "executing 'has_failure_plan'", "handled"}));
}

TEST(GoalStates, NoPlanForThemMeansNoEvents) {
  auto result = run_program("!g.\n+!g <- .print(g).\n");
  EXPECT_EQ(result.lines_of("ag"), Lines{"g"});
}

TEST(HardDeadline, AGoalStillPursuedAtItsDeadlineFailsWithDeadlineReached) {
  EXPECT_EQ(run_goal_states("!start.\n+!start <- !slow[hard_deadline(50)]; .print(after).\n"
                            "+!slow <- .wait(2000); .print(late).\n"
                            "-!slow[error(E), error_msg(M)] <- .print(E, \" '\", M, \"'\").\n"),
            (Lines{"deadline_reached ''", "after"}));
}

TEST(HardDeadline, AGoalAchievedInTimeIsLeftAlone) {
  EXPECT_EQ(
      run_goal_states("!start.\n+!start <- !quick[hard_deadline(30)]; .wait(80); .print(end).\n"
                      "+!quick <- .print(quick).\n-!quick <- .print(failed).\n"),
      (Lines{"quick", "end"}));
}

}  // namespace
}  // namespace teamd
