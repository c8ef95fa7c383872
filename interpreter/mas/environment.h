// Environments written in C++: chosen by `environment:` in the .mas2j, they execute the
// agents' actions asynchronously (reporting success or failure later) and give agents
// percepts. The runtime calls execute() from agents' threads; implementations must be
// thread-safe and call `done` exactly once, from any thread.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/agent_host.h"
#include "terms/term.h"

namespace teamd {

class Runtime;

class Environment {
 public:
  virtual ~Environment() = default;
  // Called once before agents run; `runtime` stays valid until stop().
  virtual void start(Runtime& runtime) { (void)runtime; }
  virtual void execute(const std::string& agent, const Term& action, ActionCallback done) = 0;
  // Called when the MAS stops (before agents are destroyed).
  virtual void stop() {}
  // True while the environment may still produce percepts on its own (keeps an
  // otherwise idle MAS running).
  virtual bool busy() const { return false; }
};

// Makes an environment from the .mas2j's `environment: Name(args)` term.
using EnvironmentFactory =
    std::function<std::unique_ptr<Environment>(const Term& declaration, Runtime& runtime)>;

}  // namespace teamd
