// The goal and intention internal actions through the real runtime: .desire, .intend,
// .drop_intention, .drop_desire, .drop_all_*, .drop_event, .succeed_goal, .suspended,
// .current_intention. Programs are arranged so that the output does not depend on how
// intentions interleave (a goal that parks its intention on .wait for an event that never
// comes, checks run from another intention started by a ++belief: a new focus).
#include <gtest/gtest.h>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using Lines = std::vector<std::string>;

TEST(StdlibGoals, DesireAndIntendSeeAnIntentionWithTheGoal) {
  auto run = run_program(R"(
    !start.
    +!start <- !!g(1).
    +!g(N) <- ++in_g; .wait({+never}).
    +in_g <- if (.desire(g(X))) { .print(desire(X)) };
             if (.intend(g(Y))) { .print(intend(Y)) };
             if (not .intend(h)) { .print(no_h) }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"desire(1)", "intend(1)", "no_h"}));
}

TEST(StdlibGoals, AnEventIsADesireButNotAnIntention) {
  // An atomic plan runs alone: the event +!g stays queued while it runs.
  auto run = run_program(R"(
    !start.
    @s[atomic] +!start <- !!g;
       if (.desire(g)) { .print(desire) };
       if (.intend(g)) { .print(intend) } else { .print(not_intended) };
       .drop_desire(g);
       if (.desire(g)) { .print(still) } else { .print(dropped) }.
    +!g <- .print(g_ran).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"desire", "not_intended", "dropped"}));
}

TEST(StdlibGoals, DropIntentionRemovesTheIntentionWithoutAFailureEvent) {
  auto run = run_program(R"(
    !start.
    +!start <- !!g.
    +!g <- ++in_g; .wait({+never}); .print(not_printed).
    -!g <- .print(failure_plan_ran).
    +in_g <- .drop_intention(g);
             if (.intend(g)) { .print(still) } else { .print(dropped) }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"dropped"}));
}

// As Jason 3.3.2: the calling intention is in none of the queues Jason empties.
TEST(StdlibGoals, DropAllIntentionsDropsEveryOtherIntention) {
  auto run = run_program(R"(
    !start.
    +!start <- !!a; !!b.
    +!a <- ++in(a); .wait(60); .print(a_went_on).
    +!b <- ++in(b); .wait(60); .print(b_went_on).
    +in(b) <- .wait(in(a)); .print(dropping); .drop_all_intentions; .print(goes_on).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"dropping", "goes_on"}));
}

TEST(StdlibGoals, DropEventAndDropAllEventsEmptyTheQueue) {
  auto run = run_program(R"(
    !start.
    @s[atomic] +!start <- !!g(1); !!g(2); !!h;
       .drop_event(g(1));
       if (.desire(g(1))) { .print(g1) }; if (.desire(g(2))) { .print(g2) };
       .drop_all_events;
       if (.desire(g(2)) | .desire(h)) { .print(left) } else { .print(none_left) }.
    +!g(N) <- .print(ran(N)).
    +!h <- .print(ran(h)).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"g2", "none_left"}));
}

TEST(StdlibGoals, DropAllDesiresDropsEventsAndIntentions) {
  auto run = run_program(R"(
    !start.
    +!start <- !!a.
    +!a <- ++in(a); .wait(60); .print(a_went_on).
    @c[atomic] +in(a) <- !!b; .print(dropping); .drop_all_desires; .print(goes_on).
    +!b <- .print(b_ran).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"dropping", "goes_on"}));
}

TEST(StdlibGoals, SucceedGoalEndsTheGoalAsIfItsPlanHadFinished) {
  auto run = run_program(R"(
    !start.
    +!start <- !g(7); .print(after_g).
    +!g(N) <- ++in_g; .wait({+never}); .print(not_printed).
    +in_g <- .succeed_goal(g(_)).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"after_g"}));
}

TEST(StdlibGoals, SuspendedAndResume) {
  auto run = run_program(R"(
    !start.
    +!start <- !!g.
    +!g <- ++in_g; .suspend; .print(resumed).
    +in_g <- .wait(20);
             if (.suspended(g, R)) { .print(suspended(R)) };
             .resume(g).
  )");
  EXPECT_EQ(run.lines_of("ag"),
            (Lines{"suspended(suspend_ia)", "resumed"}));  // Jason's .suspend reason
}

TEST(StdlibGoals, CurrentIntentionDescribesTheStackTopFirst) {
  auto run = run_program(R"(
    !start.
    +!start <- !sub(3).
    @sub_plan +!sub(N) <- .current_intention(intention(Id, [im(L, T, _, _) | Rest]));
       .length(Rest, D); .print(L, " ", T, " ", D); if (.number(Id)) { .print(numbered) }.
  )");
  EXPECT_EQ(run.lines_of("ag"),
            (Lines{".current_intention( intention(I,S) ) was replaced by "
                   ".intention(I,_,S,current)",  // Jason's warning
                   "sub_plan[code_line(4),code_src(\"file:ag.asl\"),source(self),url(\"file:ag."
                   "asl\")] "
                   "{ +!sub(3)[source(self)] } 1",
                   "numbered"}));
}

}  // namespace
}  // namespace teamd
