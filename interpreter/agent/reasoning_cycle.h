// Jason's reasoning cycle as one function per rule of its operational semantics:
// sense (ProcMsg), deliberate (SelEv, RelPl, ApplPl, SelAppl, AddIM) and act (SelInt,
// ExecInt, ClrInt). A short-lived view over one agent and the state it owns (CycleState,
// by reference through CycleKey); only the agent's thread uses it.
#pragma once

#include <memory>
#include <optional>

#include "agent/agent.h"
#include "agent/own_source.h"

namespace teamd {

// The step that failed: its code and position, for the failure's annotations.
struct FailedStep {
  Term code;
  SourcePos pos;
};

class ReasoningCycle {
 public:
  explicit ReasoningCycle(Agent& agent) : agent_(agent), state_(agent.cycle_state(CycleKey())) {}

  // sense(); deliberate(); act();
  void run_once();

  // ---- sense ----
  // Runs tasks posted from other threads (timers, action feedback) and moves arrived
  // messages into the mailbox.
  void queue_goal_state_events();  // goal-state events of the last cycle (Jason's meta events)
  void check_mail();
  // ProcMsg: handles at most one message per cycle.
  void process_message();
  // The deferred messages whose turn has come (CycleState::deferred_messages).
  void process_deferred_messages();
  // .wait(+Event) and .wait(Formula) met since the last check resume their intentions
  // (wait_conditions.cpp).
  void check_conditional_waits();
  // Jason's agent-state events (agent_state_events.cpp): +jag_sleeping when nothing is left
  // to do, +jag_awaking when something comes (for agents with plans for them).
  void check_sleeping();
  void check_awaking();

  // ---- deliberate ----
  // SelEv: the first event in the queue (none while an atomic intention runs).
  std::optional<Event> select_event();
  // An option: a plan whose trigger unifies with the event and whose context holds, with
  // the bindings of its first solution.
  struct Option {
    PlanPtr plan;
    std::unique_ptr<IntendedMeans> means;
  };
  // RelPl + ApplPl + SelAppl: the first applicable plan in library order; `relevant`
  // tells whether any plan had a unifying trigger.
  std::optional<Option> select_option(const Event& event, bool& relevant);
  // Jason 3's sub-plans for an event of an intention: those of the plans running in it,
  // innermost first (see subplans.cpp).
  std::optional<Option> select_scoped_option(const Event& event, bool& relevant,
                                             std::unique_ptr<IntendedMeans>& means);
  // Whether a sub-plan in the intention's scopes has a trigger like this one (Jason's
  // findEventForFailure asks the top plan's library and its fathers).
  bool has_scoped_plan(const Intention& intention, const Trigger& trigger);
  // Jason 3's e-plans: an external belief event that a sub-plan of a running plan is
  // applicable for runs that sub-plan in a new branch of the plan's intention.
  void branch_for_update_event(const Event& event);
  // ClrSatInt (Jason 3): every goal whose plan's goal condition `<: C` now holds is
  // achieved (the lowest of an intention, with what is above it).
  void clear_satisfied_intentions();
  // AddIM: pushes the option on the event's intention (or a new one).
  void add_intended_means(Event& event, Option option);
  // No plan for the event: goal failure, or discard.
  void handle_no_option(Event& event, bool relevant);

  // ---- act ----
  // SelInt: an atomic intention first, else the head of the round-robin queue.
  IntentionPtr select_intention();
  // ExecInt: runs one step of the intention's top intended means. Returns whether the
  // intention should go back in the queue.
  bool execute_step(const IntentionPtr& intention);
  // ClrInt: pops finished intended means, unifying results back into the callers.
  void clear_intention(const IntentionPtr& intention);

  // Failure of the intention's current step: posts the -!g event of the nearest goal
  // with a failure plan, or drops the intention with Jason's message.
  void generate_goal_deletion(const IntentionPtr& intention, Failure failure);

  // Fork/join: a branch ended (or failed with no handler inside the branch).
  void finish_fork_branch(const IntentionPtr& branch);
  void fail_fork_branch(const IntentionPtr& branch, Failure failure);

 private:
  bool selecting_ = false;  // a select__option rule is in the belief base (this selection)
  // add_intended_means's parts: over max_intentions, on an intention already running.
  void refuse_new_intention(const Event& event, const Plan& plan,
                            std::unique_ptr<IntendedMeans> means);
  bool push_on_intention(const IntentionPtr& intention, std::unique_ptr<IntendedMeans> means,
                         Event& event);
  bool make_room_for_failure_plan(const IntentionPtr& intention, const Event& event);
  // generate_goal_deletion's parts (failure.cpp).
  FailedStep failed_step_of(IntendedMeans& top, Failure& failure);
  std::optional<std::size_t> failure_goal_depth(const Intention& intention);
  void drop_unhandled_failure(const IntentionPtr& intention, const Failure& failure,
                              const FailedStep& failed);
  // handle_no_option's parts for an achievement goal (failure.cpp).
  void goal_states_of_unplanned_goal(const Event& event, bool relevant);
  void fail_unplanned_goal(Event& event, bool relevant);
  bool try_plan(const PlanPtr& plan, const Event& event, const Term* chosen,
                std::unique_ptr<IntendedMeans>& means, bool& relevant);
  // One function per kind of body step; each returns whether the intention goes on
  // (back in the queue) now.
  bool run_action(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_internal_action(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool select_option_rule_holds(const Event& event, const Plan& plan, const Bindings& env);
  bool run_variable_step(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool finish_internal_action(const IntentionPtr& intention, IntendedMeans& means, IaResult result);
  bool run_achieve(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_achieve_new_focus(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  // Fails the intention's step when the event queue holds max_events already.
  bool event_queue_full(const IntentionPtr& intention);
  bool run_test(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_add_belief(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_remove_belief(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_replace_belief(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_constraint(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_if(IntendedMeans& means, const Step& step);
  bool run_while(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_for(const IntentionPtr& intention, IntendedMeans& means, const Step& step);
  bool run_fork(const IntentionPtr& intention, IntendedMeans& means, const Step& step);

  Agent& agent_;
  CycleState& state_;
  std::vector<IntentionPtr> branches_;  // e-plan branches made this cycle, queued after AddIM
};

// The first `plan.var_count` variables of `env` as one standalone term, and their
// unification into a fresh plan's bindings (Jason's triggerUnif for sub-plans).
Term plan_variables(const Plan& plan, const Bindings& env);
bool inherit_bindings(const Term& chosen, Bindings& env);
inline bool remembers_bindings(const Plan& plan) {
  return !plan.subplans.empty() || !plan.goal_condition.is_nil();
}

// source_self(), with_source_self(): agent/own_source.h.

// Jason's failure annotations for the failed step `code` (error, error_msg, code,
// code_src, code_line) added to `literal`.
Term add_failure_annots(const Term& literal, const Failure& failure, const Term& code,
                        const SourcePos& pos);

}  // namespace teamd
