// Jason 3.3 actions teamd added for issue 12, through the real runtime, with the output
// Jason 3.3.2 prints for the same programs: .at, .signal, .relevant_plan, .plan_label,
// .intention/2..4, the directory facilitator (.df_*), .list_files, the agent-state events
// jag_sleeping / jag_awaking and .stopMAS(Deadline) with +jag_shutting_down.
#include <gtest/gtest.h>

#include <filesystem>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::AgentSource;
using testing::run_agents;
using testing::run_program;
using Lines = std::vector<std::string>;

TEST(JasonAt, PostsTheEventAfterTheDelayAndRejectsOtherTimes) {
  auto run = run_program(R"(
!s.
+!s <- .at("now +300", {+!g(1)}); .at("now +1 s", {+!g(2)}); .at("now + 100 ms", {+b});
  .print(scheduled).
+!g(X) <- .print(g(X)); if (X == 2) { .at("later", {+!h}) }.
+b <- .print(b).
-!g(X)[error(E), error_msg(M)] <- .print(E, " ", M).
)");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"scheduled", "b", "g(1)", "g(2)",
                                       "internal_action The time parameter ('later') of the "
                                       "internal action 'at' is not implemented!"}));
}

TEST(JasonSignal, PostsEventsWithSourceSelfAndSignalsAsAnnotatedBeliefEvents) {
  auto run = run_program(R"(
!s.
+sig[A] <- .print("sig ", A).
+!h[source(S)] <- .print("h from ", S).
+!s <- .signal({+sig}); .signal({+sig}, type_signal); .signal({+!h}).
)");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"sig source(self)", "sig signal", "h from self"}));
}

TEST(JasonPlans, RelevantPlanAndPlanLabelBacktrack) {
  auto run = run_program(R"(
!s.
@p1 +!g(1) <- .print(one).
@p2 +!g(X) : X > 5 <- .print(big).
+!s <- .findall(L, .relevant_plan({+!g(_)}, P) & .plan_label(P, L), Ls); .print(Ls);
  .plan_label(P1, p1); .plan_label(P1, L1); .print(L1);
  .findall(L2, .plan_label(_, L2), All); .length(All, N); .print(N).
)");
  EXPECT_EQ(run.lines_of("ag"),
            (Lines{"[p1[source(self),url(\"file:ag.asl\")],p2[source(self),url(\"file:ag.asl\")]]",
                   "p1[source(self),url(\"file:ag.asl\")]", "3"}));
}

TEST(JasonIntention, IntentionGivesIdStateAndStack) {
  auto run = run_program(R"(
!s.
+!s <- !!other;
  .intention(I, S, _, current); .print(I, " ", S);
  .findall(St, .intention(_, St), Sts); .print(Sts);
  .intention(I, _, [im(Lb, T, B, _)|_]); .print(T).
+!other <- .wait(1000).
)");
  const Lines lines = run.lines_of("ag");
  ASSERT_EQ(lines.size(), 3u) << run.output();
  EXPECT_EQ(lines[0], "1 running");
  EXPECT_EQ(lines[1], "[running,waiting[reason(wait(2)[time(1000)])]]");
  EXPECT_EQ(lines[2], "{ +!s[source(self)] }");
}

TEST(JasonAgentState, SleepingAndAwakingEventsFollowTheAgentsWork) {
  auto run = run_agents({AgentSource{"a", R"(
!s.
+!s <- .wait(100); .send(b, tell, x); .wait(100); .send(b, achieve, y); .wait(300).
)"},
                         AgentSource{"b", R"(
+jag_sleeping <- .print(sleeping).
+jag_awaking <- .print(awaking).
+x <- .print(got_x).
+!y <- .print(got_y); .wait(100); .print(after_wait).
)"}});
  EXPECT_EQ(run.lines_of("b"), (Lines{"sleeping", "awaking", "got_x", "sleeping", "awaking",
                                      "got_y", "after_wait", "sleeping"}));
}

TEST(JasonAgentState, StopMasWithADeadlineLetsTheAgentsShutDown) {
  auto run = run_agents({AgentSource{"a", R"(
!s.
+!s <- .print(start); .wait(100); .stopMAS(300).
+jag_shutting_down(T) <- .print("shutting down in ", T); .wait(100); .print(still_running); .wait(1000); .print(never).
)"},
                         AgentSource{"b", "+jag_shutting_down(T) <- .print(\"b: \", T).\n"}});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("a"), (Lines{"start", "shutting down in 300", "still_running"}));
  EXPECT_EQ(run.lines_of("b"), (Lines{"b: 300"}));
}

TEST(JasonAgentState, ASleepingAgentHandlesTheShutdownEventBeforeItsAwaking) {
  auto run =
      run_agents({AgentSource{"a", "!s.\n+!s <- .wait(100); .stopMAS(300).\n"}, AgentSource{"b", R"(
+jag_sleeping <- .print(sleeping).
+jag_awaking <- .print(awaking).
+jag_shutting_down(T) <- .print("die in ", T).
)"}});
  EXPECT_EQ(run.lines_of("b"), (Lines{"sleeping", "die in 300", "awaking", "sleeping"}));
}

TEST(JasonGoals, DropFutureIntentionDropsTheIntentionsThatWillAchieveTheGoal) {
  auto run = run_program(R"(
!s.
!k.
+!k <- .wait(100); !go(1); .print(k_done).
+!go(X) <- .print(go(X)).
+!s <- .wait(20); .drop_future_intention(go(_)); .wait(300); .print(s_done).
)");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"s_done"}));
}

TEST(JasonClone, TheCloneHasTheBeliefsAndPlansButNotTheIntentions) {
  auto run = run_agents({AgentSource{"main", R"(
test(1).
!start.
+!start <- +a(40); .print("expected [bob] 10 :41 "); .clone("bob"); .send(bob, tell, p(10)).
+p(X) : a(V) & test(T) <- .print(X, " : ", V + T).
)"}});
  EXPECT_EQ(run.lines_of("main"), (Lines{"expected [bob] 10 :41 "}));
  EXPECT_EQ(run.lines_of("bob"), (Lines{"10 : 41"}));
}

TEST(JasonDirectory, ProvidersAreFoundAndSubscribersTold) {
  auto run = run_agents({AgentSource{"a", R"(
!s.
+!s <- .df_register(sell); .df_register("buy", x); .wait(200); .df_deregister(buy); .df_search(buy, L); .print(L).
)"},
                         AgentSource{"b", R"(
!s.
+!s <- .df_subscribe(sell); .wait(100); .df_register(sell); .df_search(sell, L); .print(L);
  .df_search("sell", L2); .length(L2, N); .print(N).
+provider(A, S)[source(X)] <- .print("provider ", A, " ", S, " from ", X).
)"},
                         AgentSource{"c", R"(
!s.
+!s <- .wait(50); .df_subscribe(sell).
+provider(A, S)[source(X)] <- .print("provider ", A, " ", S, " from ", X).
)"}});
  EXPECT_EQ(run.lines_of("a"), (Lines{"[]"}));
  EXPECT_EQ(run.lines_of("b"),
            (Lines{"provider a sell from df", "provider b sell from df", "[a,b]", "2"}));
  EXPECT_EQ(run.lines_of("c"), (Lines{"provider a sell from df", "provider b sell from df"}));
}

TEST(JasonFiles, ListFilesListsTheProjectFolderOnly) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir.path() / "src" / "sub");
  dir.write("src/b.asl", "");
  dir.write("src/a.txt", "");
  dir.write("src/sub/c.asl", "");
  const std::string project = dir.write("lf.mas2j", "MAS lf { agents: a; }\n");
  dir.write("a.asl", R"(!s.
+!s <- .list_files("src", L); .print(L);
  .list_files("./src", ".*[.]asl", L2); .print(L2);
  .list_files("nothere", L3); .print(L3);
  .list_files("/etc", L4); .print(L4).
-!s[error_msg(M)] <- .print(M).
)");
  auto result = testing::run_teamd({project, "--threads", "1"});
  EXPECT_EQ(result.out,
            "[a] [\"src/a.txt\",\"src/b.asl\",\"src/sub/c.asl\"]\n"
            "[a] [\"./src/b.asl\",\"./src/sub/c.asl\"]\n"
            "[a] []\n"
            "[a] list_files: the folder '/etc' is outside the project folder\n")
      << result.err;
}

}  // namespace
}  // namespace teamd
