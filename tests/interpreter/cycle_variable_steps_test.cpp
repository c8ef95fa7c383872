// A variable as a body formula (Jason's "body variable"): it runs what it is bound to, an
// internal action or an environment action; unbound, or bound to a non-literal, it fails the
// goal with Jason's error ids and messages.
#include <gtest/gtest.h>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using Lines = std::vector<std::string>;

TEST(VariableSteps, ABoundVariableRunsItsInternalAction) {
  auto run = run_program(R"(
    !t.
    +!t <- A = .print(hello); A; B = .concat("a", "b", R); B; .print(R).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"hello", "ab"}));
}

// A test goal of a free variable fails as Jason's does; bound, it is the query of its value.
TEST(VariableSteps, ATestGoalOfAFreeVariableMustBeGround) {
  auto run = run_program(R"(
    ~p(1). q(3).
    !t1.
    +!t1 <- ?E; .print(E).
    -!t1[error(E), error_msg(M)] <- .print(E, " ", M); !t2.
    +!t2 <- ?~N; .print(N).
    -!t2[error(E), error_msg(M)] <- .print(E, " ", M); !t3.
    +!t3 <- N = p(1); ?~N; .print(N).
  )");
  EXPECT_EQ(run.lines_of("ag"),
            (Lines{"body_var_without_value file:ag.asl:4: Variable 'E' must be ground.",
                   "body_var_without_value file:ag.asl:6: Variable '~N' must be ground.", "p(1)"}));
}

TEST(VariableSteps, AnUnboundOrNonLiteralVariableFailsTheGoal) {
  auto run = run_program(R"(
    !u. !w.
    +!u <- C; .print(not_here).
    -!u[error(E), error_msg(M)] <- .print(E, " ", M).
    +!w <- D = 3; D.
    -!w[error(E), error_msg(M)] <- .print(E, " ", M).
  )");
  EXPECT_EQ(
      run.lines_of("ag"),
      (Lines{"body_var_without_value file:ag.asl:3: Variable 'C' must be ground.",
             "body_var_not_literal file:ag.asl:5: Variable 'D' must be a Literal and not '3' to be "
             "used in 'D'."}));
}

// An arithmetic function as a body formula loads (Jason accepts it). One that cannot be
// evaluated is reported and run as an environment action (Jason's way; without an
// environment the goal fails with action_failed); one whose value is a number fails the goal.
TEST(VariableSteps, AnArithmeticFunctionAsAFormula) {
  auto run = run_program(R"(
    !u. !w.
    +!u <- math.median([1,a]); .print(not_here).
    -!u[error(E), code(C)] <- .print(E, " ", C).
    +!w <- math.median([1,3]); .print(not_here).
    -!w[error(E), error_msg(M)] <- .print(E, " ", M).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"Error in 'math.median([1,a])' (ag.asl:3) -- math.median "
                                       "needs '[1,a]' made of numeric elements.",
                                       "action_failed math.median([1,a])",
                                       "body_formula_not_literal ag.asl:5: 'math.median([1,3])' is "
                                       "the number 2, not a body formula"}))
      << run.output();
}

}  // namespace
}  // namespace teamd
