// Issue 14, defect 6: what an agent or a project may consume, with the real teamd binary.
// Each runaway ends with a clear error (the agent, the plan's trigger, file:line) instead of
// std::bad_alloc and SIGABRT: `#100000000` clones (refused at load with the position, also by
// `teamd check`), string doubling, an `!!` bomb, a fork bomb, list growth (the memory
// watchdog), and --max-time while the project is still loading.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <string>

#include "process_fixture.h"

namespace teamd::reliability {
namespace {

struct Ran {
  int status = -1;
  std::string out, err;
  double seconds = 0;
};

Ran run_teamd(std::vector<std::string> args, int limit_ms = 60000) {
  const auto start = std::chrono::steady_clock::now();
  ChildProcess teamd(teamd_args(std::move(args)));
  const auto status = teamd.wait_exit(limit_ms);
  wait_for_end_of_output(teamd);
  Ran r;
  r.status = status ? *status : -1;
  r.out = teamd.out();
  r.err = teamd.err();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string text(const Ran& r) {
  return "status " + std::to_string(r.status) + "\n" + r.out + r.err;
}

TEST(Budgets, a_hundred_million_clones_are_refused_at_load_with_the_position) {
  MissionDir dir;
  dir.write("ok.asl", "!go.\n+!go <- .print(hi).\n");
  const std::string mas2j =
      dir.write("many.mas2j", "MAS many {\n  agents:\n    ok ok.asl #100000000;\n}\n");
  const Ran run = run_teamd({mas2j, "--max-time", "20"});
  EXPECT_EQ(run.status, 2) << text(run);
  EXPECT_NE(
      run.err.find("many.mas2j:3:5: error: agent ok: the MAS would have more than 1000000 agents"),
      std::string::npos)
      << text(run);
  EXPECT_LT(run.seconds, 5) << text(run);
  const Ran check = run_teamd({"check", mas2j});
  EXPECT_EQ(check.status, 2) << text(check);
  EXPECT_NE(check.err.find("many.mas2j:3:5: error: agent ok: the MAS would have more than"),
            std::string::npos)
      << text(check);
}

TEST(Budgets, string_doubling_ends_with_an_error_naming_agent_plan_and_line) {
  MissionDir dir;
  const std::string asl =
      dir.write("doubler.asl", "!d(\"ab\").\n+!d(S) <- .concat(S, S, T); !d(T).\n");
  const Ran run = run_teamd({asl, "--max-time", "60"});
  // No failure plan handled it: the intention is dropped as Jason drops a failed one, the
  // run ends by itself with status 6 (a budget hit, unhandled) and a line naming the agent;
  // the agent's output names the agent, the plan and the line.
  EXPECT_EQ(run.status, 6) << text(run);
  EXPECT_NE(run.err.find("teamd: agent doubler: 1 intention dropped by a budget, no failure plan "
                         "(string_too_long 1)"),
            std::string::npos)
      << text(run);
  EXPECT_NE(run.out.find("[doubler] No failure event was generated for +!d("), std::string::npos)
      << text(run);
  EXPECT_NE(run.out.find("(file:doubler.asl:2): .concat: the string would be longer than 67108864 "
                         "bytes (max_string_bytes)"),
            std::string::npos)
      << text(run);
}

TEST(Budgets, list_doubling_by_concat_ends_at_max_list_length) {
  MissionDir dir;
  dir.write("lists.asl", "!g([1]).\n+!g(L) <- .concat(L, L, M); !g(M).\n");
  const std::string mas2j =
      dir.write("lists.mas2j", "MAS lists { agents: lists [max_list_length=1000]; }\n");
  const Ran run = run_teamd({mas2j, "--max-time", "30"});
  EXPECT_EQ(run.status, 6) << text(run);
  EXPECT_NE(run.out.find("(file:lists.asl:2): .concat: the list would have more than 1000 elements "
                         "(max_list_length)"),
            std::string::npos)
      << text(run);
}

TEST(Budgets, a_budget_a_failure_plan_handles_keeps_status_0) {
  MissionDir dir;
  dir.write("lists.asl",
            "!g([1]).\n+!g(L) <- .concat(L, L, M); !g(M).\n"
            "-!g(_)[error(E), code_line(Line)] <- .print(\"handled \", E, \" at line \", Line).\n");
  const std::string mas2j =
      dir.write("lists.mas2j", "MAS lists { agents: lists [max_list_length=1000]; }\n");
  const Ran run = run_teamd({mas2j, "--max-time", "30"});
  EXPECT_EQ(run.status, 0) << text(run);
  EXPECT_NE(run.out.find("[lists] handled list_too_long at line 2"), std::string::npos)
      << text(run);
  EXPECT_EQ(run.out.find("No failure event was generated"), std::string::npos) << text(run);
  EXPECT_EQ(run.err.find("dropped by a budget"), std::string::npos) << text(run);
}

// Status 6 is for budgets only: an ordinary unhandled failure (Jason's behaviour) keeps 0;
// each agent that hit budgets gets one line, its budgets counted; a MAS budget's status
// (--max-time 124) is not replaced.
TEST(Budgets, an_unhandled_budget_ends_the_run_with_status_6_and_a_line_per_agent) {
  MissionDir dir;
  dir.write("loops.asl", "!w(1). !w(2). !w(3).\n+!w(_) <- while (true) { .print(x) }.\n");
  dir.write("deep.asl", "!r(0).\n+!r(N) <- ?p(N).\np(N) :- p(N + 1).\n");
  dir.write("plain.asl", "!f.\n+!f <- .fail.\n");
  const std::string mas2j =
      dir.write("six.mas2j",
                "MAS six { agents: loops [max_loop_iterations=100, verbose=0]; "
                "deep [max_query_size=10000]; plain; }\n");
  const Ran run = run_teamd({mas2j, "--max-time", "30"});
  EXPECT_EQ(run.status, 6) << text(run);
  EXPECT_NE(
      run.err.find(
          "teamd: agent loops: 3 intentions dropped by a budget, no failure plan (loop_limit 3)"),
      std::string::npos)
      << text(run);
  EXPECT_NE(
      run.err.find(
          "teamd: agent deep: 1 intention dropped by a budget, no failure plan (query_limit 1)"),
      std::string::npos)
      << text(run);
  EXPECT_EQ(run.err.find("teamd: agent plain:"), std::string::npos) << text(run);
  MissionDir plain_dir;
  const Ran plain =
      run_teamd({plain_dir.write("plain.asl", "!f.\n+!f <- .fail.\n"), "--max-time", "30"});
  EXPECT_EQ(plain.status, 0) << text(plain);
  MissionDir timed;
  timed.write("late.asl", "!w. !s.\n+!w <- while (true) { .print(x) }.\n+!s <- .wait(100000).\n");
  const Ran late =
      run_teamd({timed.write("late.mas2j",
                             "MAS late { agents: late [max_loop_iterations=10, verbose=0]; }\n"),
                 "--max-time", "2"});
  EXPECT_EQ(late.status, 124) << text(late);
  EXPECT_NE(late.err.find("(loop_limit 1)"), std::string::npos) << text(late);
}

TEST(Budgets, an_intention_bomb_hits_max_events_or_max_intentions_and_teamd_stays_up) {
  MissionDir dir;
  dir.write("bomb.asl", "!b.\n+!b <- !!b; !!b.\n");
  const std::string mas2j = dir.write(
      "bomb.mas2j", "MAS bomb { agents: bomb [max_events=20000, max_intentions=20000]; }\n");
  const Ran run = run_teamd({mas2j, "--max-time", "3"});
  EXPECT_EQ(run.status, 124) << run.err;  // bounded, running until --max-time (not SIGABRT)
  const bool events =
      run.out.find("more than 20000 pending events (max_events)") != std::string::npos;
  const bool intentions =
      run.out.find("more than 20000 intentions (max_intentions)") != std::string::npos;
  EXPECT_TRUE(events || intentions) << run.out.substr(0, 2000);
  EXPECT_NE(run.out.find("(file:bomb.asl:2)"), std::string::npos) << run.out.substr(0, 2000);
}

TEST(Budgets, a_fork_bomb_stops_at_max_agents) {
  MissionDir dir;
  dir.write("fork.asl",
            "!f.\n+!f <- .create_agent(fork, \"fork.asl\"); .create_agent(fork, \"fork.asl\").\n");
  const std::string mas2j = dir.write("fork.mas2j", "MAS fork { agents: fork; }\n");
  const Ran run = run_teamd({mas2j, "--max-agents", "300", "--max-time", "60"});
  EXPECT_NE(run.status, 124) << text(run);
  EXPECT_NE(
      run.out.find("cannot create agent fork: the MAS has 300 agents, its limit (--max-agents)"),
      std::string::npos)
      << run.out.substr(0, 3000);
  EXPECT_NE(run.out.find("(file:fork.asl:2)"), std::string::npos) << run.out.substr(0, 3000);
}

TEST(Budgets, list_growth_ends_at_the_memory_budget) {
  MissionDir dir;
  const std::string asl =
      dir.write("grow.asl", "!g([]).\n+!g(L) <- !g([1, 2, 3, 4, 5, 6, 7, 8|L]).\n");
  const Ran run = run_teamd({asl, "--max-memory", "200", "--max-time", "120"}, 130000);
  EXPECT_EQ(run.status, 4) << text(run);
  EXPECT_NE(run.err.find("teamd: memory budget of 200 MiB exceeded"), std::string::npos)
      << text(run);
}

TEST(Budgets, max_time_is_honoured_while_loading) {
  MissionDir dir;
  dir.write("ok.asl", "!go.\n+!go <- .print(hi).\n");
  const std::string mas2j = dir.write("slow.mas2j", "MAS slow { agents: ok ok.asl #300000; }\n");
  const Ran run = run_teamd({mas2j, "--max-time", "0.05"});
  EXPECT_EQ(run.status, 124) << run.err;
  EXPECT_NE(run.err.find("teamd: --max-time of 0.05 s reached while loading the project, stopping"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace teamd::reliability
