// The runtime's percept API, which every environment uses (Runtime::add_percept,
// set_percept ...): order and source(percept), keyed percepts overwriting what the agent
// has not taken, batching into one delivery, and back-pressure on a busy agent.
#include <gtest/gtest.h>

#include <algorithm>

#include "agent_fixture.h"
#include "mas/environment.h"
#include "mas/runtime.h"
#include "syntax/parse.h"

namespace teamd {
namespace {

using testing::run_program;
using testing::RunOptions;
using Lines = std::vector<std::string>;

Term percept_p(double n) { return Term::structure(intern("p"), {Term::number(n)}); }
Term percept_pose(double n) { return Term::structure(intern("pose"), {Term::number(n)}); }

TEST(PerceptApi, ChangesReachTheAgentInOrderWithSourcePercept) {
  RunOptions options;
  options.setup = [](Runtime& runtime) {
    runtime.add_percept("ag", percept_p(1));
    runtime.add_percept("ag", percept_p(2));
    runtime.remove_percept("ag", percept_p(1));
  };
  auto run = run_program(R"(
      +p(X)[source(percept)] <- .print("add ", X).
      -p(X)[source(percept)] <- .print("del ", X).
    )",
                         options);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("ag"), (Lines{"add 1", "add 2", "del 1"}));
  EXPECT_TRUE(run.believes("ag", "p(2)[source(percept)]"));
}

TEST(PerceptApi, ChangesQueuedTogetherAreOneDelivery) {
  std::size_t pending = 0;
  RunOptions options;
  options.setup = [&pending](Runtime& runtime) {
    for (int i = 0; i < 100; ++i) runtime.add_percept("ag", percept_p(i));
    pending = runtime.pending_percepts("ag");
  };
  auto run = run_program("+p(99) <- .count(p(_), N); .print(N).\n", options);
  EXPECT_EQ(pending, 100u);
  EXPECT_EQ(run.lines_of("ag"), (Lines{"100"}));
  EXPECT_EQ(run.runtime->pending_percepts("ag"), 0u);
}

TEST(PerceptApi, AKeyedPerceptNotYetTakenIsOverwritten) {
  std::size_t pending = 0;
  RunOptions options;
  options.setup = [&pending](Runtime& runtime) {
    for (int i = 1; i <= 50; ++i) runtime.set_percept("ag", "pose", percept_pose(i));
    pending = runtime.pending_percepts("ag");
  };
  auto run = run_program("+pose(X) <- .print(X).\n", options);
  EXPECT_EQ(pending, 1u);  // a flood of reports costs one queued change
  EXPECT_EQ(run.lines_of("ag"), (Lines{"50"}));
}

// An environment whose action move(N) sets the keyed percept pose(N).
class PoseEnvironment final : public Environment {
 public:
  void start(EnvironmentHost& host) override { host_ = &host; }
  void execute(const std::string& agent, const Term& action, ActionCallback done) override {
    if (action.functor() == intern("move")) {
      host_->set_percept(agent, "pose", percept_pose(action.arg(0).number_value()));
    } else if (action.functor() == intern("vanish")) {
      host_->clear_percept(agent, "pose");
    }
    done(ActionOutcome{});
  }

 private:
  EnvironmentHost* host_ = nullptr;
};

TEST(PerceptApi, AKeyedPerceptReplacesTheValueTheAgentHasAndClears) {
  RunOptions options;
  options.setup = [](Runtime& runtime) {
    runtime.set_environment(std::make_unique<PoseEnvironment>());
  };
  auto run = run_program(R"(
      !go.
      +!go <- move(1); move(2); .findall(X, pose(X), L); .print(L);
              vanish; .findall(X, pose(X), E); .print(E).
      -pose(X) <- .print("lost ", X).
    )",
                         options);
  EXPECT_EQ(run.exit_code, 0);
  const Lines lines = run.lines_of("ag");
  EXPECT_NE(std::find(lines.begin(), lines.end(), "[2]"), lines.end()) << run.output();
  EXPECT_NE(std::find(lines.begin(), lines.end(), "[]"), lines.end()) << run.output();
  EXPECT_NE(std::find(lines.begin(), lines.end(), "lost 1"), lines.end()) << run.output();
  EXPECT_NE(std::find(lines.begin(), lines.end(), "lost 2"), lines.end()) << run.output();
}

constexpr const char* kBusyAgent = R"(
    !a. !b. !c. !d.
    +!a : p(1) <- .print("a sees p").
    +!a <- .print("a does not see p").
    +!b. +!c. +!d.
    +p(1) <- .print("p arrives").
  )";

TEST(PerceptApi, AnAgentWithManyEventsTakesPerceptsLater) {
  RunOptions options;
  options.runtime.max_events_for_percepts = 2;  // the agent starts with 4 goal events
  options.setup = [](Runtime& runtime) { runtime.add_percept("ag", percept_p(1)); };
  auto run = run_program(kBusyAgent, options);
  const Lines lines = run.lines_of("ag");
  EXPECT_NE(std::find(lines.begin(), lines.end(), "a does not see p"), lines.end()) << run.output();
  EXPECT_NE(std::find(lines.begin(), lines.end(), "p arrives"), lines.end()) << run.output();
}

TEST(PerceptApi, AnAgentWithFewEventsTakesPerceptsAtOnce) {
  RunOptions options;
  options.setup = [](Runtime& runtime) { runtime.add_percept("ag", percept_p(1)); };
  auto run = run_program(kBusyAgent, options);
  const Lines lines = run.lines_of("ag");
  EXPECT_NE(std::find(lines.begin(), lines.end(), "a sees p"), lines.end()) << run.output();
}

TEST(PerceptApi, PerceptsForNoSuchAgentAreNotKept) {
  std::size_t pending = 1;
  RunOptions options;
  options.setup = [&pending](Runtime& runtime) {
    runtime.add_percept("nobody", percept_p(1));
    runtime.set_percept("nobody", "pose", percept_pose(1));
    pending = runtime.pending_percepts("nobody");
  };
  auto run = run_program("", options);
  EXPECT_EQ(pending, 0u);
}

}  // namespace
}  // namespace teamd
