// Intentions as stacks of intended means. An intended means is a plan being executed: its
// bindings (plan variables in slots 0..var_count-1, the event's after them) and a stack of
// cursors into its body (if/while/for/fork blocks push a cursor). Owned by one agent.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "logic/bindings.h"
#include "logic/solver.h"
#include "program/plan.h"

namespace teamd {

struct ForkJoin;

struct Cursor {
  enum class Kind { plan, branch, while_loop, for_loop, fork_branch };
  Kind kind = Kind::plan;
  BodyPtr body;
  std::size_t index = 0;
  const Step* control = nullptr;     // the while/for step that opened this cursor
  Bindings::Mark mark;               // bindings before the loop, restored after it
  std::unique_ptr<Query> for_query;  // the lazy solutions of a for
  std::uint64_t iterations = 0;      // loop bodies started (AgentSettings::max_loop_iterations)
};

struct IntendedMeans {
  PlanPtr plan;
  Trigger trigger;  // the event's trigger as the plan unified it (Jason's IM trigger)
  Bindings env;
  std::vector<Cursor> cursors;
  bool returns_bindings = false;       // an achieve/test subgoal: unify back into the caller
  std::optional<Term> return_literal;  // set by tail-call optimisation (ground)
  // A -!g plan: the stack depth of the +!g intended means whose failure it handles
  // (everything from there up is dropped when it ends).
  std::optional<std::size_t> handles_failure_at;
  // Jason's triggerUnif: the plan's variables as they were when the plan was chosen (after
  // its context), for a plan with sub-plans or a goal condition; nil otherwise. Sub-plans
  // start from these bindings, and the goal condition is tested in them.
  Term chosen;

  // The step to run next: in the innermost open block; a loop whose body is done answers
  // with its own step (to test its condition again); nullptr when the plan is done.
  const Step* current_step();
  bool finished() { return current_step() == nullptr; }
  // Moves past the current step.
  void advance();
  // True when the current step is the plan's last (nothing follows it in any block).
  bool at_last_step();

 private:
  void close_finished_blocks();

 public:
};

enum class IntentionState : std::uint8_t {
  running,                 // in the run queue
  waiting_event,           // its subgoal or belief event is queued
  waiting_timer,           // .wait(ms)
  waiting_action,          // an environment action is executing
  waiting_message,         // a synchronous ask
  waiting_condition,       // .wait(Formula) / .wait(+Event)
  waiting_join,            // fork: waiting for its branches
  waiting_goal_condition,  // its top plan's body is done, its goal condition `<: C` not yet
  suspended,               // .suspend
  done,
};

struct Intention {
  std::uint64_t id = 0;
  std::vector<std::unique_ptr<IntendedMeans>> stack;
  IntentionState state = IntentionState::running;
  std::uint64_t wait_token = 0;    // changes on every suspension; stale resumptions are ignored
  std::shared_ptr<ForkJoin> fork;  // set on the intentions of fork branches
  std::size_t fork_depth = 0;      // stack size at the fork point (branches share the IMs below)
  bool suspended_by_user = false;
  // A branch made for a sub-plan of an external belief event (Jason 3's e-plan): the
  // intention whose plan has that sub-plan, the depth of that plan's intended means there,
  // and the goal the intention pursued then (what `.done` achieves).
  std::weak_ptr<Intention> g_intention;
  std::size_t g_depth = 0;
  std::optional<Trigger> g_goal;

  IntendedMeans* top() { return stack.empty() ? nullptr : stack.back().get(); }
  bool atomic() const;
};

using IntentionPtr = std::shared_ptr<Intention>;

// What a waiting intention waits on, as Jason names it (wait(Id)[time(Ms)] for a timed
// .wait, else its current step); nil when it has no step.
Term wait_reason(const Intention& intention);

// A fork point: the parent intention waits until all (|&|) or the first (|||) branch ends.
struct ForkJoin {
  bool wait_all = true;
  std::size_t pending = 0;
  IntentionPtr parent;
  std::vector<std::weak_ptr<Intention>> branches;
  bool done = false;
};

}  // namespace teamd
