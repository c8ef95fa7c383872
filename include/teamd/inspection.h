// Looking into a running MAS (the web inspector's source, docs/inspector.md): snapshots of
// the agents and their minds as plain values, a ring of the last cycles, and Jason's debug mode.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace boost::asio {
class io_context;
}

namespace teamd {

class Runtime;

namespace inspect {

// One agent as the MAS view lists it. Counters are as of the end of its last turn.
struct AgentSummary {
  std::string name;
  std::string state;  // running (has work), waiting (intentions wait), idle, paused, stopped
  std::uint64_t cycles = 0;
  std::size_t events = 0, intentions = 0, mailbox = 0;  // queue lengths
  std::uint64_t messages_in = 0, messages_out = 0;      // in all (rates: the client's deltas)
  bool paused = false;
};

struct MasSnapshot {
  double mission_ms = 0;
  bool paused = false;               // the whole MAS (Jason's debug mode)
  bool stopping = false;             // .stopMAS, a signal, idleness or --max-time
  std::vector<AgentSummary> agents;  // in name order
};

struct BeliefView {
  std::string key;                   // "functor/arity" ("~f/1" strongly negated): the group
  std::string text;                  // with annotations, as Jason prints it; rules "h :- b"
  std::vector<std::string> args;     // each argument's text (annotations left out)
  std::vector<std::string> sources;  // the terms inside source(...) annotations
  bool rule = false;
};

struct EventView {
  std::string trigger;          // "+!g(1)[source(self)]"
  bool internal = false;        // a subgoal or a belief change of an intention
  std::uint64_t intention = 0;  // the intention waiting for it (internal), else 0
};

struct MeansView {      // one intended means
  std::string label;    // the plan's label (with its annotations)
  std::string trigger;  // the event's trigger as the plan unified it
  std::string step;     // the step to run next ("" when its body is done)
  std::string file;     // where that step (or the plan, without one) is in the source
  std::uint32_t line = 0;
  std::string plan_file;
  std::uint32_t plan_line = 0;
  std::string plan_text;  // the plan, as Jason prints it
  std::string bindings;   // "{X=1, Y=a}"
};

struct IntentionView {
  std::uint64_t id = 0;
  std::string state;             // running, waiting_event, waiting_timer, waiting_action, ...
  std::vector<MeansView> stack;  // top (the running plan) first
};

struct PlanView {
  std::string label, text, file;
  std::uint32_t line = 0;
};

struct MindSnapshot {
  std::string agent;
  std::uint64_t cycle = 0;  // cycles the agent had run when this was taken
  double mission_ms = 0;
  std::vector<BeliefView> beliefs;
  std::vector<EventView> events;
  std::vector<IntentionView> intentions;
  std::size_t mailbox = 0;
  std::vector<PlanView> plans;  // only when MindRequest::plans
};

struct MindRequest {
  bool plans = false;  // also the plan library (large, rarely changes)
};

}  // namespace inspect

// Attached to a runtime from its construction until after run() has returned (create it
// before run(), destroy it after). Off (no Inspection) costs the runtime one pointer test
// per turn; on, only what clients ask for is computed. Thread-safe.
class Inspection {
 public:
  struct Options {
    std::size_t history = 50;  // cycles kept per watched agent
  };
  explicit Inspection(Runtime& runtime);
  Inspection(Runtime& runtime, Options options);
  ~Inspection();
  Inspection(const Inspection&) = delete;
  Inspection& operator=(const Inspection&) = delete;

  // Any thread: counters only, no agent is stopped or read while it runs.
  inspect::MasSnapshot mas() const;
  std::vector<std::string> agent_names() const;  // the agents alive
  double mission_ms() const;
  bool stopping() const;  // .stopMAS, a signal, idleness or --max-time
  // The runtime's executor (timers, robot links; run by Runtime::run()'s thread): where
  // a server answering clients belongs.
  boost::asio::io_context& io_context();
  // The agent's mind, taken on its own thread between two cycles (paused or not); `done`
  // runs there. False when there is no such agent.
  bool request_mind(const std::string& agent, inspect::MindRequest request,
                    std::function<void(inspect::MindSnapshot)> done);
  // While watched, the agent's mind after each of its cycles is kept, the last
  // Options::history of them (the inspector's history to step back through).
  void watch(const std::string& agent, bool on);
  std::vector<inspect::MindSnapshot> history(const std::string& agent) const;

  // Jason's debug mode. An empty name: the whole MAS. A paused agent runs no cycle (its
  // messages wait in its mailbox); step runs one cycle of each paused agent meant (of an
  // agent that has nothing to do: none). A paused MAS is not idle: it does not end.
  void pause(const std::string& agent = {});
  void resume(const std::string& agent = {});
  void step(const std::string& agent = {});

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace teamd
