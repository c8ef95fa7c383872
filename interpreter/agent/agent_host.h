// What an agent needs from the MAS it runs in: output, message routing, the clock and
// timers, environment actions, and control of the MAS. Implemented by the runtime
// (mas/) and by test fixtures. Methods may be called from any agent's thread.
#pragma once

#include <teamd/action_outcome.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/message.h"
#include "program/mas_project.h"
#include "util/clock.h"
#include "util/expected.h"

namespace teamd {

class Agent;

// ActionOutcome, ActionCallback: <teamd/action_outcome.h>.

class AgentHost {
 public:
  virtual ~AgentHost() = default;
  // One line of agent output, already without the "[name] " prefix.
  virtual void output(const Agent& agent, std::string_view line) = 0;
  // Text as it is, no prefix, no newline added (.print of an agent with verbose=0).
  virtual void output_text(const Agent& agent, std::string_view text) { output(agent, text); }
  // Routes a message; an error when the receiver does not exist.
  virtual Expected<bool> send(const Message& message) = 0;
  virtual std::vector<std::string> agent_names() const = 0;
  // The same as atoms, in the same order (.broadcast: no string per receiver).
  virtual std::vector<AtomId> agent_atoms() const {
    std::vector<AtomId> atoms;
    for (const std::string& name : agent_names()) atoms.push_back(intern(name));
    return atoms;
  }
  virtual const Clock& clock() const = 0;
  // Runs `task` on the agent's own thread once mission time `delay_ms` has passed.
  virtual void after(Agent& agent, double delay_ms, std::function<void(Agent&)> task) = 0;
  // Starts an environment action; `done` is called (from any thread) when it ends.
  virtual void execute_action(Agent& agent, const Term& action, ActionCallback done) = 0;
  virtual void stop_mas(int exit_code) = 0;
  // An intention of `agent` was dropped by a per-agent budget (`error`, e.g. loop_limit)
  // that no failure plan handled: the runtime ends such a run with status 6.
  virtual void budget_exceeded(const Agent& agent, AtomId error) { (void)agent, (void)error; }
  // .stopMAS(Deadline) as Jason's stopAgs: every agent gets the event
  // +jag_shutting_down(Deadline), and the MAS stops `deadline_ms` later. Default: at once.
  virtual void stop_mas_after(int exit_code, double deadline_ms) {
    (void)deadline_ms;
    stop_mas(exit_code);
  }
  // Creates an agent from source; returns its name (made unique when taken).
  virtual Expected<std::string> create_agent(const std::string& name, const std::string& source,
                                             const Agent& creator) = 0;
  virtual bool kill_agent(const std::string& name) = 0;
  // .clone(Name): a new agent with a copy of `source`'s beliefs and plans (no events, no
  // intentions); returns its name (made unique when taken).
  virtual Expected<std::string> clone_agent(const Agent& source, const std::string& name) {
    (void)source;
    return Error{"cannot clone agent " + name + ": this host creates no agents"};
  }
  // Jason's directory facilitator (.df_register ...); a host without one has no services.
  // Registering or subscribing tells each subscriber provider(Agent, "Service") from "df".
  virtual void df_register(const std::string& agent, const std::string& service) {
    (void)agent, (void)service;
  }
  virtual void df_deregister(const std::string& agent, const std::string& service) {
    (void)agent, (void)service;
  }
  virtual std::vector<std::string> df_search(const std::string& service) const {
    (void)service;
    return {};
  }
  virtual void df_subscribe(const std::string& agent, const std::string& service) {
    (void)agent, (void)service;
  }
  // The folder agents' relative file names are read from (.list_files): the project's.
  // Empty: the current directory.
  virtual std::string project_folder() const { return ""; }
  // A monotonically increasing message id ("mid" + n), unique across the MAS.
  virtual std::uint64_t next_message_number() = 0;
};

}  // namespace teamd
