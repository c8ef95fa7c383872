// Bounds instead of crashes: runaway recursion in rules, deep terms, huge lists, runaway
// loops, and the mailbox, event-queue and message-size limits, each through the real Runtime.
// A limit reached is an error for that intention (agent, plan, source line); the rest of the
// MAS goes on.
#include <gtest/gtest.h>

#include <chrono>

#include "agent/agent.h"
#include "mas_fixture.h"
#include "measures.h"
#include "sanitizer_pace.h"
#include "stdlib/stdlib.h"

namespace teamd::reliability {
namespace {

using WallClock = std::chrono::steady_clock;

// A second intention that must keep running (and finish) while the first runs away.
constexpr const char* ticker =
    "!tick(0).\n"
    "+!tick(N) : N < 20 <- .wait(1); !tick(N + 1).\n"
    "+!tick(20) <- .print(ticks_done).\n";

TEST(RuleRecursion, p_implies_p_is_an_error_of_the_querying_intention) {
  AgentSettings settings;
  settings.query_limits.max_steps = 200'000;  // the default (50M) takes seconds, not forever
  const auto start = WallClock::now();
  const MasRun run = run_agents({{"bob", std::string("p :- p.\n!t.\n+!t <- ?p.\n") + ticker}},
                                test_options(settings));
  EXPECT_EQ(run.status, 6) << run.text();  // a budget dropped an intention, unhandled
  EXPECT_LT(seconds_since(start), 30);
  // The agent (the output's [bob] prefix), the plan (+!t) and the line (3) are named.
  EXPECT_TRUE(run.has("No failure event was generated for +!t")) << run.text();
  EXPECT_TRUE(run.has("code_line(3)")) << run.text();
  EXPECT_TRUE(run.has("Error in 'p' (file:bob.asl:3)")) << run.text();  // Jason's text
  EXPECT_TRUE(run.has("resolution steps")) << run.text();
  EXPECT_TRUE(run.has("ticks_done")) << run.text();
}

TEST(RuleRecursion, growing_recursion_is_bounded_by_query_size_with_default_limits) {
  // q(N) :- q(N+1): each step binds a new variable and builds a bigger term. Before
  // QueryLimits::max_size this ran 50M steps and took gigabytes.
  const auto start = WallClock::now();
  const MasRun run = run_agents(
      {{"bob",
        "q(N) :- q(N + 1).\n!t.\n+!t <- ?q(0).\n"
        "-!t[error_msg(M), code_line(L)] <- .print(\"t failed at line \", L, \": \", M).\n"},
       {"alice", ticker}});
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_LT(seconds_since(start), 60);
  EXPECT_TRUE(run.has("t failed at line 3: query exceeded")) << run.text();
  EXPECT_TRUE(run.has("ticks_done")) << run.text();
}

TEST(RuleRecursion, branching_recursion_is_bounded_with_default_limits) {
#ifdef TEAMD_UNDER_TSAN
  // One agent on one thread running into a limit of a million goals: minutes under TSan,
  // and nothing it can find; the ordinary and ASan builds run it.
  GTEST_SKIP() << "single-threaded and slow under TSan";
#endif
  // p :- p & p grows the goal list; r :- r. r. grows the choice points.
  const MasRun run = run_agents(
      {{"bob",
        "p :- p & p.\nr :- r.\nr.\n!t.\n!u.\n+!t <- ?p.\n+!u <- .findall(x, r, L); .print(never).\n"
        "-!t[error_msg(M)] <- .print(\"t: \", M).\n-!u[error_msg(M)] <- .print(\"u: \", M).\n"}});
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("t: query exceeded")) << run.text();
  EXPECT_TRUE(run.has("u: ")) << run.text();
  EXPECT_FALSE(run.has("never")) << run.text();
}

TEST(HugeData, a_list_of_a_million_elements_built_by_a_recursive_plan) {
  const MasRun run = run_agents(
      {{"bob",
        "!build(1000000, []).\n"
        "+!build(0, L) <- .length(L, N); .print(length, N); L = [F|_]; .print(first, F);\n"
        "  .nth(999999, L, Last); .print(last, Last).\n"
        "+!build(N, L) <- !build(N - 1, [N|L]).\n"}},
      test_options({}, 300));
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("length1000000")) << run.text();
  EXPECT_TRUE(run.has("first1")) << run.text();
  EXPECT_TRUE(run.has("last1000000")) << run.text();
}

TEST(HugeData, a_term_nested_a_million_deep) {
  // f(f(f(...))) built one level per goal: unifying, printing and destroying it must not
  // overflow the C++ stack.
  const MasRun run =
      run_agents({{"bob",
                   "!deep(1000000, a).\n"
                   "+!deep(0, T) <- T = f(X); .print(built); +t(T); ?t(U); .print(stored);\n"
                   "  .term2string(T, S); .length(S, Len); .print(chars, Len).\n"
                   "+!deep(N, T) <- !deep(N - 1, f(T)).\n"
                   "-!deep(_, _)[error_msg(M)] <- .print(\"deep failed: \", M).\n"}},
                 test_options({}, 300));
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("built")) << run.text();
  EXPECT_TRUE(run.has("stored")) << run.text();
  EXPECT_TRUE(run.has("chars")) << "printing stops at its depth limit: " << run.text();
}

TEST(RunawayLoop, while_true_fails_after_max_loop_iterations_and_others_keep_running) {
  AgentSettings settings;
  settings.max_loop_iterations = 10'000;
  const MasRun run =
      run_agents({{"bob", std::string("!spin.\n+!spin <- while (true) { X = 1 }.\n") + ticker}},
                 test_options(settings));
  EXPECT_EQ(run.status, 6) << run.text();  // a budget dropped an intention, unhandled
  const long error = run.find("while loop at bob.asl:2:11 exceeded 10000 iterations");
  EXPECT_GE(error, 0) << run.text();
  EXPECT_TRUE(run.has("No failure event was generated for +!spin")) << run.text();
  EXPECT_TRUE(run.has("ticks_done")) << run.text();
}

TEST(RunawayLoop, for_over_a_huge_range_fails_after_max_loop_iterations) {
  AgentSettings settings;
  settings.max_loop_iterations = 1'000;
  const MasRun run =
      run_agents({{"bob",
                   "!go.\n+!go <- for (.range(I, 1, 1000000000)) { Y = I }; .print(never).\n"
                   "-!go[error(E), error_msg(M)] <- .print(E, \": \", M).\n"}},
                 test_options(settings));
  EXPECT_TRUE(run.has("loop_limit: for loop at bob.asl:2:9 exceeded 1000 iterations"))
      << run.text();
  EXPECT_FALSE(run.has("never"));
}

TEST(RunawayLoop, the_limit_is_an_agent_option_in_mas2j) {
  ProjectDir dir("loop-option");
  dir.write("bob.asl", "!spin.\n+!spin <- while (true) { X = 1 }.\n");
  const std::string project =
      dir.write("p.mas2j", "MAS p { agents: bob [max_loop_iterations=500]; }\n");
  const MasRun run = run_project(project);
  EXPECT_TRUE(run.has("exceeded 500 iterations")) << run.text();

  std::string error;
  dir.write("q.mas2j", "MAS q { agents: bob [max_loop_iterations=\"lots\"]; }\n");
  run_project((dir.path() / "q.mas2j").string(), test_options(), &error);
  EXPECT_NE(error.find("option max_loop_iterations needs a positive integer"), std::string::npos)
      << error;
}

TEST(Mailbox, a_full_mailbox_fails_the_senders_step_and_nothing_is_dropped) {
  AgentSettings settings;
  settings.max_mailbox = 5;
  RuntimeOptions options = test_options(settings);
  options.threads = 1;  // the sender's turn runs before the receiver reads its mail
  const MasRun run =
      run_agents({{"alice",
                   "!flood.\n+!flood <- for (.range(I, 1, 20)) { .send(bob, tell, n(I)) }.\n"
                   "-!flood[error(E), error_msg(M)] <- .print(E, \": \", M).\n"},
                  {"bob", "+n(I) <- .print(got, I).\n"}},
                 options);
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("[alice] mailbox_full: the mailbox of bob is full")) << run.text();
  int got = 0;
  for (const std::string& l : run.lines) got += l.find("[bob] got") == 0;
  EXPECT_EQ(got, 5) << "every message sent was received: " << run.text();
}

TEST(Mailbox, broadcast_to_a_full_mailbox_fails_too) {
  AgentSettings settings;
  settings.max_mailbox = 3;
  RuntimeOptions options = test_options(settings);
  options.threads = 1;
  const MasRun run =
      run_agents({{"alice",
                   "!flood.\n+!flood <- for (.range(I, 1, 10)) { .broadcast(tell, n(I)) }.\n"
                   "-!flood[error(E), error_msg(M)] <- .print(E, \": \", M).\n"},
                  {"bob", "+n(I) <- .print(got, I).\n"}},
                 options);
  EXPECT_TRUE(run.has("[alice] mailbox_full: the mailbox of bob is full")) << run.text();
  int got = 0;
  for (const std::string& l : run.lines) got += l.find("[bob] got") == 0;
  EXPECT_EQ(got, 3) << run.text();
}

TEST(MessageSize, content_over_max_message_bytes_fails_the_send) {
  AgentSettings settings;
  settings.max_message_bytes = 10'000;
  const MasRun run = run_agents(
      {{"alice",
        "!go.\n+!go <- .findall(X, .range(X, 1, 100), Small); .send(bob, tell, l(Small));\n"
        "  .findall(X, .range(X, 1, 10000), Big); .send(bob, tell, l(Big)); .print(never).\n"
        "-!go[error(E), error_msg(M)] <- .print(E, \": \", M).\n"},
       {"bob", "+l(L) <- .length(L, N); .print(got, N).\n"}},
      test_options(settings));
  EXPECT_TRUE(run.has("[bob] got100")) << run.text();
  EXPECT_TRUE(run.has("[alice] message_too_big: the message content is larger than 10000 bytes"))
      << run.text();
  EXPECT_FALSE(run.has("never"));
}

// The event queue: a step that would add an event to a full queue fails.
class NullHost final : public AgentHost {
 public:
  std::vector<std::string> lines;
  void output(const Agent&, std::string_view line) override { lines.emplace_back(line); }
  Expected<bool> send(const Message&) override { return true; }
  std::vector<std::string> agent_names() const override { return {"bob"}; }
  const teamd::Clock& clock() const override { return clock_; }
  void after(Agent&, double, std::function<void(Agent&)>) override {}
  void execute_action(Agent&, const Term&, ActionCallback done) override { done({}); }
  void stop_mas(int) override {}
  Expected<std::string> create_agent(const std::string&, const std::string&,
                                     const Agent&) override {
    return Error{"no"};
  }
  bool kill_agent(const std::string&) override { return false; }
  std::uint64_t next_message_number() override { return ++n_; }

 private:
  teamd::Clock clock_;
  std::uint64_t n_ = 0;
};

TEST(EventQueue, a_step_adding_to_a_full_event_queue_fails) {
  IaRegistry actions;
  register_standard_library(actions);
  for (const char* body : {"!!h", "+b(1)", "!h"}) {
    SCOPED_TRACE(body);
    NullHost host;
    AgentSettings settings;
    settings.max_events = 3;
    Agent agent("bob", host, actions, settings);
    auto program = parse_agent_text(std::string("!g.\n+!g <- ") + body +
                                        "; .print(after).\n+!h <- true.\n"
                                        "-!g[error(E), error_msg(M)] <- .print(E, \": \", M).\n",
                                    "bob.asl");
    ASSERT_TRUE(program.ok());
    ASSERT_TRUE(agent.load(*program.value, "").ok());
    for (int i = 0; i < 5; ++i)
      agent.add_external_event(Trigger{TriggerOp::add, TriggerType::achieve, Term::atom("h")});
    agent.run(50);
    ASSERT_EQ(host.lines.size(), 1u);
    EXPECT_EQ(host.lines.front(), "event_queue_full: more than 3 pending events (max_events)");
  }
}

}  // namespace
}  // namespace teamd::reliability
