// Suspension without blocking: an intention waiting on .wait, an environment action or a
// condition never stops the agent's other intentions or its mail.
#include <gtest/gtest.h>

#include <atomic>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::AgentSource;
using testing::run_agents;
using testing::run_program;
using testing::RunOptions;
using Lines = std::vector<std::string>;

// An environment whose actions end `delay_ms` of mission time after they start; actions
// named `fail_*` fail with reason "refused" and the extra annotation env(refused).
class DelayedEnvironment final : public Environment {
 public:
  explicit DelayedEnvironment(double delay_ms, std::shared_ptr<std::vector<std::string>> log)
      : delay_ms_(delay_ms), log_(std::move(log)) {}
  void start(EnvironmentHost& host) override { runtime_ = &host; }
  void execute(const std::string& agent, const Term& action, ActionCallback done) override {
    log_->push_back(agent + ":" + to_string(action));
    const bool fails = atom_name(action.functor()).rfind("fail_", 0) == 0;
    runtime_->schedule_at(runtime_->clock().now_ms() + delay_ms_, [fails, done = std::move(done)] {
      if (fails) {
        done(ActionOutcome{false, "refused",
                           Term::structure(intern("env"), {Term::atom("refused")})});
      } else {
        done(ActionOutcome{});
      }
    });
  }

 private:
  double delay_ms_;
  std::shared_ptr<std::vector<std::string>> log_;
  EnvironmentHost* runtime_ = nullptr;
};

RunOptions with_environment(double delay_ms, std::shared_ptr<std::vector<std::string>> log) {
  RunOptions options;
  options.setup = [delay_ms, log](Runtime& runtime) {
    runtime.set_environment(std::make_unique<DelayedEnvironment>(delay_ms, log));
  };
  return options;
}

TEST(Suspension, AWaitingIntentionNeverBlocksTheOthers) {
  auto run = run_program(R"(
    !a.
    !b.
    +!a <- .wait(100); .print(a_done).
    +!b <- .print(b1); .print(b2); .print(b3).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"b1", "b2", "b3", "a_done"}));
}

TEST(Suspension, WaitingForAnEventResumesWhenItHappensWithItsBindings) {
  auto run = run_program(R"(
    !w.
    !t.
    +!w <- .wait({+go(X)}); .print(got(X)).
    +!t <- .print(telling); .wait(30); +go(3).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"telling", "got(3)"}));
}

TEST(Suspension, WaitingForAFormulaResumesWhenItHolds) {
  auto run = run_program(R"(
    c(0).
    !w.
    !t.
    +!w <- .wait(c(N) & N >= 3); .print(reached).
    +!t : c(N) & N < 5 <- -+c(N + 1); .print(N + 1); !t.
    +!t.
  )");
  const Lines lines = run.lines_of("ag");
  auto reached = std::find(lines.begin(), lines.end(), "reached");
  ASSERT_NE(reached, lines.end()) << run.output();
  // c(3) is believed right after "2" is printed, not before.
  auto two = std::find(lines.begin(), lines.end(), "2");
  ASSERT_NE(two, lines.end());
  EXPECT_LT(two - lines.begin(), reached - lines.begin());
}

TEST(Suspension, AWaitWithATimeoutFailsWithWaitTimeout) {
  auto run = run_program(R"(
    !w.
    !e.
    +!w <- .wait(never_true, 40).
    -!w[error(E), error_msg(M)] <- .print(E); .print(M).
    +!e <- .wait({+never}, 20).
    -!e[error(E)] <- .print(e(E)).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"e(wait_timeout)", "wait_timeout", "timeout in .wait"}));
}

TEST(Suspension, AWaitWithAnElapsedArgumentDoesNotFailOnTimeout) {
  auto run = run_program(R"(
    !w.
    +!w <- .wait(never_true, 30, T); if (T >= 30) { .print(elapsed) }.
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"elapsed"}));
}

TEST(Suspension, AnActingIntentionWaitsWhileTheOthersRun) {
  auto log = std::make_shared<std::vector<std::string>>();
  auto run = run_program(R"(
    !act.
    !talk.
    +!act <- move(1); .print(moved).
    +!talk <- .print(t1); .print(t2); .print(t3).
  )",
                         with_environment(60, log));
  EXPECT_EQ(run.lines_of("ag"), (Lines{"t1", "t2", "t3", "moved"}));
  EXPECT_EQ(*log, (Lines{"ag:move(1)"}));
}

TEST(Suspension, AnActingIntentionWaitsWhileTheAgentHandlesMessages) {
  auto log = std::make_shared<std::vector<std::string>>();
  auto run = run_agents({AgentSource{"robot", R"(
      !act.
      +!act <- move(1); .print(moved).
      +hello(N)[source(S)] <- .print(hello(N, S)).
    )"},
                         AgentSource{"friend", R"(
      !greet.
      +!greet <- .wait(10); .send(robot, tell, hello(1)); .send(robot, tell, hello(2)).
    )"}},
                        with_environment(200, log));
  EXPECT_EQ(run.lines_of("robot"), (Lines{"hello(1,friend)", "hello(2,friend)", "moved"}))
      << run.output();
}

TEST(Suspension, AFailedEnvironmentActionFailsTheGoalWithTheReason) {
  auto log = std::make_shared<std::vector<std::string>>();
  auto run = run_program(R"(
    !act.
    +!act <- fail_grab(box); .print(never).
    -!act[error(E), error_msg(M), env(R)] <- .print(E); .print(M); .print(R).
  )",
                         with_environment(10, log));
  EXPECT_EQ(run.lines_of("ag"), (Lines{"action_failed", "refused", "refused"})) << run.output();
}

TEST(Suspension, SuspendAndResumeAnotherIntention) {
  auto run = run_program(R"(
    !worker.
    !boss.
    +!worker <- .print(w1); .wait(20); .print(w2).
    +!boss <- .suspend(worker); .wait(80); .print(resuming); .resume(worker).
  )");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"w1", "resuming", "w2"})) << run.output();
}

}  // namespace
}  // namespace teamd
