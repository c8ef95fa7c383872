// The rules of the reasoning cycle, observed through real programs: SelEv (events FIFO),
// RelPl/ApplPl/SelAppl (first applicable plan in source order), AddIM (`!g` on the same
// intention, `!!g` on a new one, `+b` and `++b`), SelInt (round robin, atomic plans),
// ClrInt (results unified back, tail calls in constant space).
#include <gtest/gtest.h>

#include <fstream>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using testing::RunOptions;
using Lines = std::vector<std::string>;

// test.intention(Id, Depth): the calling intention's id and stack depth.
void register_intention_probe(Runtime& runtime) {
  runtime.internal_actions().add("test.intention", [](IaCall& call) {
    Intention* i = call.intention();
    if (!i) return IaResult::fail();
    if (!call.unify_arg(0, Term::number(static_cast<double>(i->id)))) return IaResult::fail();
    if (!call.unify_arg(1, Term::number(static_cast<double>(i->stack.size()))))
      return IaResult::fail();
    return IaResult::success();
  });
}

RunOptions with_probe() {
  RunOptions options;
  options.setup = register_intention_probe;
  return options;
}

TEST(SelectEvent, EventsAreHandledInTheOrderTheyWereQueued) {
  // The atomic plan queues three external events before any of them can be selected.
  auto run = run_program(R"(
    !start.
    @s[atomic] +!start <- ++x(1); ++x(2); ++x(3).
    +x(N) <- .print(N).
  )");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("ag"), (Lines{"1", "2", "3"}));
}

TEST(SelectEvent, InitialGoalsAreAchievedInSourceOrder) {
  auto run = run_program(R"(
    !go(first). !go(second). !go(third).
    +!go(X) <- .print(X).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"first", "second", "third"}));
}

TEST(SelectOption, TheFirstApplicablePlanInSourceOrderIsChosen) {
  auto run = run_program(R"(
    !start.
    +!start <- !g(20); !g(7); !g(1).
    +!g(X) : X > 10 <- .print(big(X)).
    +!g(X) : X > 5  <- .print(medium(X)).
    +!g(X)          <- .print(small(X)).
    +!g(X)          <- .print(never(X)).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"big(20)", "medium(7)", "small(1)"}));
}

TEST(SelectOption, AContextBacktracksOverBeliefsAndRulesAndTheFirstSolutionIsUsed) {
  auto run = run_program(R"(
    p(1). p(3). p(5).
    big(X) :- p(X) & X > 2.
    !start.
    +!start : big(X) & X \== 3 <- .print(X).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"5"}));
}

TEST(SelectOption, APlanWhoseTriggerAnnotationsAreNotInTheEventIsNotRelevant) {
  auto run = run_program(R"(
    !start.
    +!start <- +b(1); +b(2)[x].
    +b(N)[x] <- .print(annotated(N)).
    +b(N)    <- .print(plain(N)).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"plain(1)", "annotated(2)"}));
}

TEST(SelectIntention, IntentionsTakeOneStepEachInRoundRobin) {
  // Jason's trace for this program (conformance f_intentions): the second intention
  // starts one cycle after the first, then they alternate.
  auto run = run_program(R"(
    !a.
    !b.
    +!a <- .print("a1"); .print("a2"); .print("a3").
    +!b <- .print("b1"); .print("b2"); .print("b3").
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"a1", "a2", "b1", "a3", "b2", "b3"}));
}

TEST(SelectIntention, AnAtomicPlanRunsAloneUntilItEnds) {
  auto run = run_program(R"(
    !a.
    !b.
    +!a <- .print(a1); .print(a2); .print(a3).
    @b[atomic] +!b <- .print(b1); .print(b2); .print(b3).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"a1", "b1", "b2", "b3", "a2", "a3"}));
}

TEST(SelectIntention, AnAtomicPlanKeepsTheAgentThroughItsSubgoals) {
  auto run = run_program(R"(
    !a.
    !b.
    +!a <- .print(a1); .print(a2); .print(a3).
    @b[atomic] +!b <- .print(b1); !sub; .print(b3).
    +!sub <- .print(sub).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"a1", "b1", "sub", "b3", "a2", "a3"}));
}

TEST(AddIntendedMeans, ASubgoalIsPushedOnTheSameIntention) {
  auto run = run_program(R"(
    !start.
    +!start <- test.intention(I, D); .print(start(D)); !sub(I).
    +!sub(Parent) <- test.intention(I, D); .print(sub(D)); if (I == Parent) { .print(same) }.
  )",
                         with_probe());
  EXPECT_EQ(run.lines_of("ag"), (Lines{"start(1)", "sub(2)", "same"}));
}

TEST(AddIntendedMeans, ANewFocusGoalStartsANewIntention) {
  auto run = run_program(R"(
    !start.
    +!start <- test.intention(I, _); !!sub(I); .print(parent_goes_on).
    +!sub(Parent) <- test.intention(I, D); .print(sub(D)); if (I \== Parent) { .print(other) }.
  )",
                         with_probe());
  EXPECT_EQ(run.lines_of("ag"), (Lines{"parent_goes_on", "sub(1)", "other"}));
}

TEST(AddIntendedMeans, ABeliefAdditionWaitsForThePlanOfItsEvent) {
  auto run = run_program(R"(
    !start.
    +!start <- +b; .print(after_b).
    +b <- test.intention(_, D); .print(in_b(D)); .print(in_b_again).
  )",
                         with_probe());
  EXPECT_EQ(run.lines_of("ag"), (Lines{"in_b(2)", "in_b_again", "after_b"}));
}

TEST(AddIntendedMeans, ANewFocusBeliefAdditionDoesNotWait) {
  auto run = run_program(R"(
    !start.
    +!start <- ++b; .print(after_b).
    +b <- test.intention(_, D); .print(in_b(D)); .print(in_b_again).
  )",
                         with_probe());
  EXPECT_EQ(run.lines_of("ag"), (Lines{"after_b", "in_b(1)", "in_b_again"}));
}

TEST(AddIntendedMeans, ABeliefAdditionWithNoPlanLetsTheIntentionGoOn) {
  auto run = run_program(R"(
    !start.
    +!start <- +b(1); -b(1); +b(2); .print(done).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"done"}));
  EXPECT_TRUE(run.believes("ag", "b(2)[source(self)]"));
  EXPECT_FALSE(run.believes("ag", "b(1)[source(self)]"));
}

TEST(ClearIntention, AFinishedSubgoalUnifiesItsResultsBackIntoTheCaller) {
  auto run = run_program(R"(
    !start.
    +!start <- !compute(5, R); .print(R); !fact(5, F); .print(F).
    +!compute(N, R) <- R = N * 2.
    +!fact(0, 1).
    +!fact(N, F) : N > 0 <- !fact(N - 1, F1); F = N * F1.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"10", "120"}));
}

TEST(ClearIntention, ATestGoalPlanUnifiesItsAnswerBack) {
  auto run = run_program(R"(
    !start.
    +!start <- ?answer(X); .print(X).
    +?answer(Y) <- Y = 42.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"42"}));
}

TEST(ClearIntention, FinishedMeansArePoppedSoTheIntentionEndsWithItsBottomPlan) {
  auto run = run_program(R"(
    !start.
    +!start <- !a; test.intention(_, D); .print(back(D)).
    +!a <- !b; test.intention(_, D); .print(a(D)).
    +!b <- test.intention(_, D); .print(b(D)).
  )",
                         with_probe());
  EXPECT_EQ(run.lines_of("ag"), (Lines{"b(3)", "a(2)", "back(1)"}));
  EXPECT_TRUE(run.runtime->find_agent("ag")->intentions().empty());
}

TEST(ClearIntention, ATailRecursiveGoalCountsToAMillionInConstantSpace) {
#ifdef TEAMD_UNDER_ASAN
  GTEST_SKIP()
      << "AddressSanitizer's quarantine keeps freed memory: resident size says nothing here";
#endif
  auto memory = std::make_shared<std::vector<double>>();
  auto depths = std::make_shared<std::vector<double>>();
  RunOptions options;
  options.runtime.max_time_s = 60;
  options.setup = [memory, depths](Runtime& runtime) {
    register_intention_probe(runtime);
    runtime.internal_actions().add("test.sample", [memory, depths](IaCall& call) {
      memory->push_back(testing::resident_bytes());
      depths->push_back(static_cast<double>(call.intention()->stack.size()));
      return IaResult::success();
    });
  };
  auto run = run_program(R"(
    !count(0).
    +!count(1000000) <- test.intention(_, D); .print(depth(D)).
    +!count(N) : N mod 100000 == 0 <- test.sample; !count(N + 1).
    +!count(N) <- !count(N + 1).
  )",
                         options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("ag"), (Lines{"depth(1)"}));
  ASSERT_EQ(depths->size(), 10u);
  for (double d : *depths) EXPECT_EQ(d, 1);
  // From the second sample on (allocators warmed up) memory must not grow with N.
  if (memory->front() > 0) {
    EXPECT_LT(memory->back() - (*memory)[1], 16.0 * 1024 * 1024);
  }
}

TEST(ClearIntention, WithoutTailCallsTheStackGrowsAndIsBounded) {
  RunOptions options = with_probe();
  options.runtime.agent_settings.tail_recursion = false;
  auto run = run_program(R"(
    !count(0).
    +!count(100) <- test.intention(_, D); .print(depth(D)).
    +!count(N) <- !count(N + 1).
  )",
                         options);
  EXPECT_EQ(run.lines_of("ag"), (Lines{"depth(101)"}));
}

}  // namespace
}  // namespace teamd
