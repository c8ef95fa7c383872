// The runtime and the teamd command: exit statuses (.stopMAS, idleness, --max-time,
// SIGTERM), isolation of agents, `teamd FILE.asl`, and --threads.
#include "mas/runtime.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "agent_fixture.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

using testing::AgentSource;
using testing::run_agents;
using testing::run_program;
using testing::run_teamd;
using testing::RunOptions;
using testing::TempDir;
using Lines = std::vector<std::string>;

TEST(Runtime, StopMasEndsTheRunWithStatusZero) {
  RunOptions options;
  options.runtime.exit_when_idle = false;
  auto run = run_program("!s.\n+!s <- .print(bye); .stopMAS.\n", options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("ag"), (Lines{"bye"}));
}

TEST(Runtime, StopMasWithAnExitValueEndsWithThatStatus) {
  RunOptions options;
  options.runtime.exit_when_idle = false;
  auto run = run_program("!s.\n+!s <- .stopMAS(0, 3).\n", options);
  EXPECT_EQ(run.exit_code, 3);
}

TEST(Runtime, AnIdleMasEndsWithStatusZero) {
  auto run = run_program("!s.\n+!s <- .print(done).\n");
  EXPECT_EQ(run.exit_code, 0);
}

TEST(Runtime, MaxTimeStopsARunningMasWithStatus124) {
  RunOptions options;
  options.runtime.max_time_s = 0.2;
  auto run = run_program("!loop.\n+!loop <- .wait(5); !loop.\n", options);
  EXPECT_EQ(run.exit_code, 124);
}

TEST(Runtime, StopFromAnotherThreadEndsTheRun) {
  RunOptions options;
  options.runtime.exit_when_idle = false;
  options.setup = [](Runtime& runtime) {
    runtime.schedule_at(30, [&runtime] { runtime.stop(7); });
  };
  auto run = run_program("", options);
  EXPECT_EQ(run.exit_code, 7);
}

TEST(Runtime, AnErrorInOneAgentDoesNotStopTheOthers) {
  RunOptions options;
  options.setup = [](Runtime& runtime) {
    runtime.internal_actions().add("test.explode",
                                   [](IaCall&) -> IaResult { throw std::runtime_error("boom"); });
  };
  auto run = run_agents({AgentSource{"bad", R"(
      !g.
      +!g <- test.explode; .print(never).
      !h.
      +!h <- .no_such_action(1).
    )"},
                         AgentSource{"good", "!g.\n+!g <- .wait(20); .print(one); .print(two).\n"}},
                        options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("good"), (Lines{"one", "two"}));
  EXPECT_FALSE(run.printed("[bad] never"));
  EXPECT_TRUE(run.printed_containing("[bad] No failure event was generated for +!h"))
      << run.output();
}

TEST(Runtime, AKilledAgentNoLongerReceivesMessages) {
  auto run = run_agents({AgentSource{"boss", R"(
      !s.
      +!s <- .kill_agent(worker); .wait(20); .send(worker, tell, x).
      -!s[error(E)] <- .print(E).
    )"},
                         AgentSource{"worker", "+x <- .print(never).\n"}});
  EXPECT_EQ(run.lines_of("boss"), (Lines{"receiver_not_found"})) << run.output();
}

// A ring of agents passing a token; each prints when it first sees it. The set of lines
// does not depend on scheduling.
std::vector<AgentSource> ring(int size, int hops) {
  std::vector<AgentSource> agents;
  for (int i = 1; i <= size; ++i) {
    const std::string next = "r" + std::to_string(i % size + 1);
    std::string text = "next(" + next +
                       ").\n"
                       "+!token(0) <- .print(last).\n"
                       "+!token(K) : next(N) <- +seen(K); .send(N, achieve, token(K - 1)).\n"
                       "+seen(_) : .count(seen(_), 1) <- .print(first_visit).\n";
    if (i == 1)
      text += "!start.\n+!start <- .wait(10); .send(r1, achieve, token(" + std::to_string(hops) +
              ")).\n";
    agents.push_back(AgentSource{"r" + std::to_string(i), text});
  }
  return agents;
}

TEST(Runtime, TwoThreadsGiveTheSameResultAsOneOnAnOrderIndependentProgram) {
  RunOptions one;
  auto single = run_agents(ring(8, 400), one);
  RunOptions two;
  two.runtime.threads = 2;
  auto pooled = run_agents(ring(8, 400), two);
  Lines a = single.lines(), b = pooled.lines();
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(single.exit_code, 0);
  EXPECT_EQ(pooled.exit_code, 0);
  EXPECT_EQ(a.size(), 9u);
  EXPECT_EQ(a, b);
  for (int i = 1; i <= 8; ++i) {
    EXPECT_EQ(single.beliefs("r" + std::to_string(i)).size(),
              pooled.beliefs("r" + std::to_string(i)).size());
    EXPECT_EQ(pooled.beliefs("r" + std::to_string(i)).size(), 51u);  // next + 50 seen
  }
}

TEST(Runtime, ManyTokensOnARingWithTwoThreadsAllArrive) {
  // Several senders at once per receiver, on two threads (busy_ring in small).
  std::vector<AgentSource> agents;
  const int size = 40, tokens = 8, hops = 20000;
  for (int i = 1; i <= size; ++i) {
    std::string text = "next(r" + std::to_string(i % size + 1) +
                       ").\n"
                       "+!token(0) <- .send(r1, achieve, done).\n"
                       "+!token(K) : next(N) <- .send(N, achieve, token(K - 1)).\n";
    if (i == 1) {
      text += "remaining(" + std::to_string(tokens) +
              ").\n!start.\n"
              "+!start <- for (.range(T, 1, " +
              std::to_string(tokens) +
              ")) {"
              " .concat(\"r\", T * 5, S); .term2string(A, S); .send(A, achieve, token(" +
              std::to_string(hops) +
              ")) }.\n"
              "@d1[atomic] +!done : remaining(1) <- .print(all_arrived).\n"
              "@d2[atomic] +!done : remaining(R) <- -+remaining(R - 1).\n";
    }
    agents.push_back(AgentSource{"r" + std::to_string(i), text});
  }
  RunOptions options;
  options.runtime.threads = 2;
  options.runtime.max_time_s = 30;
  auto run = run_agents(agents, options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines(), (Lines{"[r1] all_arrived"})) << run.output().substr(0, 2000);
}

TEST(Runtime, NoAgentRunsOnTwoThreadsAtOnceAndEveryTokenArrivesOnce) {
  // test.inside marks the agent as running on this thread while it yields a few times: a
  // second thread running the same agent meanwhile is caught.
  struct Watch {
    std::mutex mutex;
    std::map<std::string, int> inside;
    int overlaps = 0;
  };
  auto watch = std::make_shared<Watch>();
  RunOptions options;
  options.runtime.threads = 2;
  options.runtime.max_time_s = 60;
  options.setup = [watch](Runtime& runtime) {
    runtime.internal_actions().add("test.inside", [watch](IaCall& call) {
      const std::string& name = call.agent().name();
      {
        std::lock_guard lock(watch->mutex);
        if (watch->inside[name]++ != 0) ++watch->overlaps;
      }
      for (int i = 0; i < 3; ++i) std::this_thread::yield();
      std::lock_guard lock(watch->mutex);
      --watch->inside[name];
      return IaResult::success();
    });
  };
  std::vector<AgentSource> agents;
  const int size = 20, tokens = 6, hops = 1000;
  for (int i = 1; i <= size; ++i) {
    std::string text =
        "next(r" + std::to_string(i % size + 1) +
        ").\n"
        "+!token(T, 0) <- test.inside; .send(r1, achieve, arrived(T)).\n"
        "+!token(T, K) : next(N) <- test.inside; .send(N, achieve, token(T, K - 1)).\n";
    if (i == 1) {
      text += "!start.\n+!start <- for (.range(T, 1, " + std::to_string(tokens) +
              ")) {"
              " .concat(\"r\", T * 3, S); .term2string(A, S); .send(A, achieve, token(T, " +
              std::to_string(hops) +
              ")) }.\n"
              "+!arrived(T) <- +arrived(T); .print(arrived(T)).\n";
    }
    agents.push_back(AgentSource{"r" + std::to_string(i), text});
  }
  auto run = run_agents(agents, options);
  EXPECT_EQ(run.exit_code, 0);  // idle once every token has arrived
  EXPECT_EQ(watch->overlaps, 0);
  Lines lines = run.lines();
  std::sort(lines.begin(), lines.end());
  Lines expected;
  for (int t = 1; t <= tokens; ++t) expected.push_back("[r1] arrived(" + std::to_string(t) + ")");
  EXPECT_EQ(lines, expected);
}

TEST(Runtime, TwoThreadsEndAnIdleMasOnlyAfterItsTimersAndMessages) {
  // The ping-pong goes idle between hops while a .wait is pending: only the timer's count
  // keeps the MAS alive then.
  RunOptions options;
  options.runtime.threads = 2;
  auto run = run_agents(
      {AgentSource{"ping", R"(
      !go(3).
      +!go(0) <- .print(done).
      +!go(N) <- .wait(15); .send(pong, achieve, back(N)).
      +!again(N) <- !go(N - 1).
    )"},
       AgentSource{"pong", "+!back(N)[source(S)] <- .wait(5); .send(S, achieve, again(N)).\n"}},
      options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines(), (Lines{"[ping] done"}));
}

TEST(Runtime, TwoThreadsStopAMasWithNothingToDoAtOnce) {
  RunOptions options;
  options.runtime.threads = 2;
  options.runtime.max_time_s = 30;  // idleness must end it, not the limit (status 124)
  auto run = run_agents({AgentSource{"a", "x.\n"}, AgentSource{"b", "!g.\n+!g <- .print(hi).\n"}},
                        options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines(), (Lines{"[b] hi"}));
}

// ---- the teamd command ----

const char* kLoopingAgent = "!loop.\n+!loop <- .wait(10); !loop.\n";

TEST(Runtime, AgentsOfOneSourceFileShareItsPlans) {
  TempDir dir;
  dir.write("w.asl", "+!go <- .print(go).\n@l +!stop <- .stopMAS.\n");
  const std::string file = dir.write("p.mas2j", "MAS p {\n  agents: w #3; v w.asl;\n}\n");
  auto project = parse_mas2j_file(file);
  ASSERT_TRUE(project.ok());
  Runtime runtime;
  ASSERT_TRUE(runtime.load(*project.value));
  std::vector<const Plan*> first;
  for (const PlanPtr& plan : runtime.find_agent("w1")->plans().all()) first.push_back(plan.get());
  ASSERT_EQ(first.size(), 2u);
  for (const char* name : {"w2", "w3"}) {
    const auto& plans = runtime.find_agent(name)->plans().all();
    ASSERT_EQ(plans.size(), 2u);
    EXPECT_EQ(plans[0].get(), first[0]) << name;  // the same immutable plan, not a copy
    EXPECT_EQ(plans[1].get(), first[1]) << name;
  }
  // Labels are still Jason's: the url of the source and source(self).
  EXPECT_EQ(to_string(runtime.find_agent("v")->plans().all()[1]->label),
            "l[source(self),url(\"file:w.asl\")]");
}

TEST(Runtime, AnAtomicIntentionGetsItsEventsWhileMessagesPileUp) {
  // The counter's [atomic] plan runs while 300 achieve messages keep arriving; each of its
  // -+left events must still be found among them (the cycle skips older events), and the
  // final count is exact.
  RunOptions options;
  auto run = run_agents(
      {AgentSource{"c",
                   "left(300).\n"
                   "@c[atomic] +!pong : left(L) & L > 1 <- -+left(L - 1).\n"
                   "@d[atomic] +!pong : left(1) <- .print(all); .stopMAS.\n"},
       AgentSource{"s", "!go.\n+!go <- for (.range(I, 1, 300)) { .send(c, achieve, pong) }.\n"}},
      options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("c"), (Lines{"all"}));
}

TEST(Command, ASingleAslFileRunsAsOneAgentNamedAfterIt) {
  TempDir dir;
  const std::string file =
      dir.write("hello.asl", "!s.\n+!s <- .my_name(N); .print(hi, N); .stopMAS.\n");
  auto result = run_teamd({file, "--threads", "1"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "[hello] hihello\n");
}

TEST(Command, AProjectRunsItsAgentsAndStopMasExitsZero) {
  TempDir dir;
  dir.write("a.asl", "!s.\n+!s <- .send(b, tell, hi).\n");
  dir.write("b.asl", "+hi[source(S)] <- .print(hi_from(S)); .stopMAS.\n");
  const std::string project = dir.write("p.mas2j", "MAS p {\n  agents: a; b;\n}\n");
  auto result = run_teamd({project, "--threads", "1"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "[b] hi_from(a)\n");
}

TEST(Command, MaxTimeEndsWithStatus124AndSaysSo) {
  TempDir dir;
  dir.write("looper.asl", kLoopingAgent);
  const std::string project = dir.write("p.mas2j", "MAS p {\n  agents: looper;\n}\n");
  auto result = run_teamd({project, "--threads", "1", "--max-time", "0.3"});
  EXPECT_EQ(result.exit_code, 124);
  EXPECT_NE(result.err.find("max-time"), std::string::npos) << result.err;
  EXPECT_LT(result.seconds, 3);
}

TEST(Command, SigtermStopsTheMasWithStatus143WithinTwoSeconds) {
#if defined(TEAMD_UNDER_ASAN) || defined(TEAMD_UNDER_TSAN) || defined(TEAMD_UNDER_EMULATOR)
  // The signal goes at a fixed 400 ms, before a sanitized or emulated teamd has started its agent;
  // the reliability suite's Signals/ShutdownDuringAMission.* waits for the agents instead.
  GTEST_SKIP() << "fixed 400 ms start-up assumption";
#endif
  TempDir dir;
  dir.write("looper.asl", "!s.\n+!s <- .print(started); !loop.\n+!loop <- .wait(10); !loop.\n");
  const std::string project = dir.write("p.mas2j", "MAS p {\n  agents: looper;\n}\n");
  auto result = run_teamd({project, "--threads", "2"}, 400, SIGTERM);
  EXPECT_EQ(result.exit_code, 143);
  EXPECT_LT(result.seconds, 2.4);
  EXPECT_EQ(result.out, "[looper] started\n");  // output flushed before exiting
}

TEST(Command, SigintStopsTheMasWithStatus130) {
  TempDir dir;
  const std::string file = dir.write("looper.asl", kLoopingAgent);
  auto result = run_teamd({file}, 300, SIGINT);
  EXPECT_EQ(result.exit_code, 130);
}

TEST(Command, SpeedScalesTheClockOfTheWholeMas) {
  TempDir dir;
  const std::string file =
      dir.write("waiter.asl", "!s.\n+!s <- .wait(3000); .print(done); .stopMAS.\n");
  auto result = run_teamd({file, "--speed", "10"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out, "[waiter] done\n");
  EXPECT_LT(result.seconds, 1.5);
}

TEST(Command, BadOptionsAndMissingFilesExitWithStatusTwo) {
  EXPECT_EQ(run_teamd({}).exit_code, 2);
  EXPECT_EQ(run_teamd({"--threads"}).exit_code, 2);
  EXPECT_EQ(run_teamd({"/nonexistent/x.mas2j"}).exit_code, 2);
  TempDir dir;
  const std::string file = dir.write("broken.asl", "+!g <- .print(.\n");
  auto result = run_teamd({file});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("broken.asl:1:"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace teamd
