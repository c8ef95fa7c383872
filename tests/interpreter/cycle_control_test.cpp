// Control constructs in plan bodies: if/elif/else, while, for (over formulas and lists),
// and fork/join (`|&|` waits for every branch, `|||` for the first).
#include <gtest/gtest.h>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using Lines = std::vector<std::string>;

TEST(Control, IfElifElseTakesTheFirstBranchWhoseConditionHolds) {
  auto run = run_program(R"(
    !start.
    +!start <- !t(20); !t(7); !t(1).
    +!t(X) <- if (X > 10) { .print(big) } elif (X > 5) { .print(medium) } else { .print(small) }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"big", "medium", "small"}));
}

TEST(Control, TheBindingsOfAnIfConditionRemainAfterIt) {
  auto run = run_program(R"(
    colour(sky, blue).
    !start.
    +!start <- if (colour(sky, C)) { .print(in(C)) }; .print(after(C)).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"in(blue)", "after(blue)"}));
}

TEST(Control, AFailedIfConditionLeavesNoBindingsForTheElseBranch) {
  auto run = run_program(R"(
    c(0).
    !start.
    +!start <- if (c(N) & N > 5) { .print(big) } else { if (.ground(N)) { .print(bound) } else { .print(free) } }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"free"}));
}

TEST(Control, WhileRepeatsWhileItsConditionHolds) {
  auto run = run_program(R"(
    c(0).
    !start.
    +!start <- while (c(N) & N < 3) { .print(N); -+c(N + 1) }; .print(done).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"0", "1", "2", "done"}));
}

TEST(Control, AWhileWhoseConditionIsFalseRunsNoIteration) {
  auto run = run_program(R"(
    !start.
    +!start <- while (false) { .print(never) }; .print(done).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"done"}));
}

TEST(Control, ForRunsOnceForEachSolutionOfAFormula) {
  auto run = run_program(R"(
    p(1). p(2). p(3).
    !start.
    +!start <- for (p(X) & X > 1) { .print(X) }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"2", "3"}));
}

TEST(Control, ForOverAListAndTheBindingsAreRestoredAfterTheLoop) {
  auto run = run_program(R"(
    !start.
    +!start <- X = outer;
               for (.member(Y, [a, b, c])) { Z = Y; .print(Y, Z) };
               .print(X);
               if (.ground(Y)) { .print(y_bound) } else { .print(y_free) };
               if (.ground(Z)) { .print(z_bound) } else { .print(z_free) }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"aa", "bb", "cc", "outer", "y_free", "z_free"}));
}

TEST(Control, NestedLoopsRunTheInnerLoopForEachOuterIteration) {
  auto run = run_program(R"(
    !start.
    +!start <- for (.member(I, [1, 2])) { for (.member(J, [a, b])) { .print(I, J) } }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"1a", "1b", "2a", "2b"}));
}

TEST(Control, ForkAndJoinWaitsForEveryBranch) {
  auto run = run_program(R"(
    !start.
    +!start <- (!a |&| !b); .print(joined).
    +!a <- .print(a1); .wait(30); .print(a2).
    +!b <- .print(b1).
  )");
  const Lines lines = run.lines_of("ag");
  ASSERT_EQ(lines.size(), 4u) << run.output();
  EXPECT_EQ(lines.back(), "joined");
  EXPECT_NE(std::find(lines.begin(), lines.end(), "a2"), lines.end());
}

TEST(Control, ForkOrContinuesWithTheFirstBranchAndDropsTheOthers) {
  auto run = run_program(R"(
    !start.
    +!start <- (!slow ||| !fast); .print(joined).
    +!slow <- .wait(200); .print(slow_done).
    +!fast <- .print(fast_done).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"fast_done", "joined"}));
}

TEST(Control, AFailedBranchOfAForkAndFailsTheForkingGoal) {
  auto run = run_program(R"(
    !start.
    +!start <- (!ok |&| !bad); .print(never).
    +!ok <- .wait(100); .print(ok_never).
    +!bad <- .fail.
    -!start <- .print(start_failed).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"start_failed"})) << run.output();
}

}  // namespace
}  // namespace teamd
