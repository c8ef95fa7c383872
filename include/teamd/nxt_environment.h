// NxtEnvironment (library teamd::nxt_bridge): the agent runtime's environment over the NXT
// bridge. Every agent whose .mas2j options carry `nxt="bt://..|tcp://..|mem://.."` owns one
// robot session (on the runtime's io_context and clock): its robot commands are the agent's
// environment actions, completing when the robot reports done or failed (the intention
// waits, the agent goes on handling messages), and the robot's events and link state become
// the agent's percepts.
// With `fake_nxt` every bound robot is an in-process FakeNxt on mem://NAME instead.
// Agents without a robot use the project's other C++ environment when one is given, else
// their actions fail with "no environment". Options, actions and percepts: docs/robots.md.
//
// Thread safety: execute() may be called from any thread; start()/stop() by the runtime.
#pragma once

#include <teamd/environment.h>
#include <teamd/robot_status.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace teamd::nxt {

struct NxtEnvironmentOptions {
  bool fake_nxt = false;   // replace every bound robot by an in-process FakeNxt
  std::uint64_t seed = 1;  // fake NXTs (seed + index) and session jitter
  std::string svg_path;    // fake NXTs: the arena with every robot's track, written at stop
  std::string arena_path;  // fake NXTs: arena file (default: the thesis table)
  // The project's `environment:` by name, for the agents without a robot.
  std::map<std::string, EnvironmentFactory> other_environments;
  int give_up_exit_code = 3;      // teamd's status when a robot with nxt_give_up="exit" is given up
  double close_budget_ms = 1500;  // real ms that stop() waits for polite closes
};

class NxtEnvironment final : public Environment {
 public:
  explicit NxtEnvironment(NxtEnvironmentOptions options = {});
  ~NxtEnvironment() override;

  void start(EnvironmentHost& host) override;
  void execute(const std::string& agent, const Term& action, ActionCallback done) override;
  void stop() override;
  bool busy() const override;
  std::vector<std::pair<std::string, std::uint64_t>> counters() const override;

  // Any thread: each robot's link, counters and what it reported (the inspector's robots
  // view; environment/robot_status.cpp).
  std::vector<RobotStatus> status() const;

  // The actions and percepts, for docs and error messages.
  static const std::vector<std::string>& action_names();

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace teamd::nxt
