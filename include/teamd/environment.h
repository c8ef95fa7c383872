// The seam between the runtime and every environment (C++ environments, the NXT bridge, and
// next the inspector and other hosts): agents' actions go out, percepts come back in.
//
// The runtime owns the percept path: changes for an agent queue in the runtime and reach
// the agent in order, batched into one task per agent cycle, and a cycle later while the
// agent has many events pending (back-pressure). A keyed percept ("pose") has one value at
// a time; a value the agent has not taken yet is overwritten, so a flood costs no backlog.
#pragma once

#include <teamd/action_outcome.h>
#include <teamd/clock.h>
#include <teamd/project.h>
#include <teamd/term.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace boost::asio {
class io_context;
}

namespace teamd {

// What an environment may do to the MAS. Thread-safe: any thread may call it.
class EnvironmentHost {
 public:
  virtual ~EnvironmentHost() = default;

  // A belief with source(percept) added or removed for `agent`, with its event.
  virtual void add_percept(const std::string& agent, const Term& literal) = 0;
  virtual void remove_percept(const std::string& agent, const Term& literal) = 0;
  // The percept under `key` becomes `literal` (the previous value removed), or none.
  virtual void set_percept(const std::string& agent, const std::string& key,
                           const Term& literal) = 0;
  virtual void clear_percept(const std::string& agent, const std::string& key) = 0;
  // Changes queued for `agent` and not yet taken.
  virtual std::size_t pending_percepts(const std::string& agent) const = 0;
  // The changes queued for `agent` so far reach it even while it has many events pending:
  // a change of state its timers must not overtake (a body or link going down or coming
  // back, whose grace the agent times).
  virtual void deliver_promptly(const std::string& agent) = 0;

  // `task` at mission time `mission_ms` on the runtime's executor, which also runs the
  // environment's own asynchronous work (sockets, timers).
  virtual void schedule_at(double mission_ms, std::function<void()> task) = 0;
  virtual boost::asio::io_context& io_context() = 0;
  virtual const Clock& clock() const = 0;
  // The project being run (<teamd/project.h>): agents and their options.
  virtual const MasProject& project() const = 0;
  // Ends the run with `exit_code`.
  virtual void stop(int exit_code) = 0;
};

// An environment: executes agents' actions asynchronously and gives agents percepts. The
// runtime calls execute() from agents' threads; implementations must be thread-safe and
// call `done` exactly once, from any thread.
class Environment {
 public:
  virtual ~Environment() = default;
  // Called once before agents run; `host` stays valid until stop().
  virtual void start(EnvironmentHost& host) { (void)host; }
  virtual void execute(const std::string& agent, const Term& action, ActionCallback done) = 0;
  // Called when the MAS stops (before agents are destroyed).
  virtual void stop() {}
  // True while the environment may still produce percepts on its own (keeps an
  // otherwise idle MAS running).
  virtual bool busy() const { return false; }
  // Named figures of what the environment did, final once stop() has returned, printed by
  // `teamd --stats` (the NXT bridge: robot frames received and sent).
  virtual std::vector<std::pair<std::string, std::uint64_t>> counters() const { return {}; }
};

// Makes an environment from the .mas2j's `environment: Name(args)` term.
using EnvironmentFactory =
    std::function<std::unique_ptr<Environment>(const Term& declaration, EnvironmentHost& host)>;

}  // namespace teamd
