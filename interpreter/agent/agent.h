// A BDI agent: belief base, plan library and circumstance (events, intentions, mailbox:
// agent/cycle_state.h), run by Jason's reasoning cycle (reasoning_cycle.cpp), the one
// other writer of that state (it gets it by reference, CycleKey). Its surface by user: the
// runtime (mas/) makes, loads, runs, feeds and inspects it; internal actions see only
// ActionContext (agent/action_context.h); the cycle has CycleState and the services;
// environments see none of it (the runtime's percept API, <teamd/environment.h>). All
// methods run on the agent's own thread except post_message() and post_task().
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/action_context.h"
#include "agent/agent_host.h"
#include "agent/agent_settings.h"
#include "agent/cycle_state.h"
#include "agent/event.h"
#include "agent/intention.h"
#include "agent/internal_action.h"
#include "agent/lazy_deque.h"
#include "agent/message.h"
#include "agent/plan_library.h"
#include "logic/belief_base.h"
#include "program/program.h"
#include "util/java_random.h"

namespace teamd {

class Agent final : public QueryHost, public ArithContext {
 public:
  // ======== the runtime (mas/): makes, loads, runs, feeds and inspects it ========
  Agent(std::string name, AgentHost& host, const IaRegistry& actions, AgentSettings settings = {});
  ~Agent() override;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  // Installs initial beliefs, rules, plans and goals. `url` names the source for plan
  // labels (Jason's url("file:main.asl")).
  Expected<bool> load(const AgentProgram& program, const std::string& url);
  // The same with the program's plans already labelled by labelled_plans(): the agents of
  // one source file then share its plans instead of each copying every one.
  Expected<bool> load(const AgentProgram& program, const std::string& url,
                      const std::vector<PlanPtr>& labelled_plans);
  // The program's plans as load() labels them (p__N for unlabelled ones, source(self),
  // url(...)); an error for a duplicate label.
  static Expected<std::vector<PlanPtr>> labelled_plans(const AgentProgram& program,
                                                       const std::string& url);

  const std::string& name() const { return name_; }
  AtomId name_atom() const { return name_atom_; }
  AgentHost& host() const { return host_; }
  const AgentSettings& settings() const { return settings_; }
  BeliefBase& beliefs() { return beliefs_; }
  PlanLibrary& plans() { return plans_; }
  const IaRegistry& actions() const { return actions_; }

  // One reasoning cycle: sense, deliberate, act.
  void reasoning_cycle();
  // Runs cycles while there is work, at most `budget`; returns how many ran.
  std::size_t run(std::size_t budget);
  std::uint64_t cycles_run() const {
    return state_.cycles_run;
  }  // in all (`teamd --stats`); its thread
  bool has_work();
  bool stopped() const { return stopped_; }
  void stop() { stopped_ = true; }

  // From other threads. Thread-safe; false when the mailbox is full (the sender's step fails).
  bool post_message(Message message);
  // Thread-safe: runs `task` on the agent's thread at the start of its next cycle.
  void post_task(std::function<void(Agent&)> task);
  // The runtime's wake-up flag: true while the agent is queued to run.
  std::atomic<bool>& scheduled() { return scheduled_; }
  // Any thread: a message or task has arrived since the last cycle took the inbox.
  bool inbox_pending() const { return state_.inbox_size.load(std::memory_order_acquire) > 0; }
  // Any thread: messages in the inbox or the mailbox, not yet taken (the inspector).
  std::size_t queued_messages() const {
    return state_.queued_messages.load(std::memory_order_relaxed);
  }

  // Percepts (mas/percept_queues.cpp) and the runtime's events: a belief added or removed
  // with its event (external when `intention` is null; whether anything changed), an
  // external event (a new intention when handled).
  bool add_belief(const Term& literal, BeliefBase::Where where, const IntentionPtr& intention);
  bool remove_belief(const Term& literal, const IntentionPtr& intention);
  void add_external_event(Trigger trigger);
  // What the inspector, the stall report and percept back-pressure read.
  LazyDeque<Event>& events() { return state_.events; }
  const std::map<std::uint64_t, IntentionPtr>& intentions() const { return state_.intentions; }

  // ======== internal actions: agent/action_context.h, their whole view of it ========
  ActionContext& action_context() { return action_context_; }

  // ======== the reasoning cycle (ReasoningCycle only: CycleKey) ========
  CycleState& cycle_state(CycleKey) { return state_; }

  // ======== services of the cycle (agent/*.cpp), also in ActionContext ========
  void print(std::string_view line);
  Intention* current_intention() { return state_.current.get(); }
  IntentionPtr find_intention(std::uint64_t id) { return state_.find_intention(id); }
  // Queues an event (every event goes through here).
  void push_event(Event event);

  // Suspends the current intention (the caller's step stays current) and returns a
  // token for resume()/fail_suspended(). `reason`: of its ^!g[state(waiting|suspended)] event.
  std::uint64_t suspend(Intention& intention, IntentionState why, const Term& reason = Term());
  // Resumes a suspended intention: `on_resume` (may be null) runs first on its top intended
  // means; then its step is done and the intention runs again. Stale tokens are ignored.
  void resume(std::uint64_t intention_id, std::uint64_t token,
              std::function<bool(IntendedMeans&)> on_resume = nullptr);
  // Fails the current step of a suspended intention.
  void fail_suspended(std::uint64_t intention_id, std::uint64_t token, Failure failure);
  // Puts a running-but-not-queued intention (e.g. after its event is handled) back in the queue.
  void requeue(const IntentionPtr& intention);

  using ConditionalWait = teamd::ConditionalWait;  // agent/cycle_state.h
  using PendingAsk = teamd::PendingAsk;            // agent/cycle_state.h
  // Ends a pending ask with `answer` (e.g. on timeout); false when it was not pending.
  bool answer_ask(const std::string& message_id, const Term& answer);

  // Goal management (.succeed_goal, .fail_goal, .drop_desire ...). Returns how many
  // goals matched. `fail_annots` (a list) are added to the literal of the failure event
  // (DropMode::fail).
  using DropMode = teamd::DropMode;  // agent/action_context.h
  int drop_goal(const Term& goal, DropMode mode, const Term& fail_annots = Term());
  void drop_intention(const IntentionPtr& intention);
  // Jason's succeed_goal for the intended means at `depth` of `intention` (a goal condition
  // that holds, `.done`): it and those above it go, the intention goes on after the goal.
  void succeed_means(const IntentionPtr& intention, std::size_t depth);

  // Jason's goal-state events: `^!g[state(S)[reason(R)]]` for an achievement goal `g` that
  // becomes pending, executing, waiting, achieved, failed, dropped or finished, queued at
  // the beginning of the next cycle ahead of the other events, and only when a plan is
  // relevant for it (nothing is done when no plan has a goal-state trigger).
  void goal_state(const Trigger& goal, std::string_view state, const Term& reason = Term()) {
    if (plans_.has_goal_state_plans()) [[unlikely]]
      queue_goal_state(goal, state, reason);
  }
  // `!g[hard_deadline(Ms)]`: fails the goal, as .fail_goal with error(deadline_reached), if
  // the intention still pursues it after Ms milliseconds.
  void schedule_hard_deadline(const IntentionPtr& intention, const Term& goal);

  // ======== the solver's (QueryHost / ArithContext) ========
  const BeliefBase& belief_base() const override { return beliefs_; }
  Expected<std::unique_ptr<SolutionSource>> formula_action(const Term& literal,
                                                           std::uint32_t offset,
                                                           Bindings& env) override;
  ArithContext* arith_context() override { return this; }
  Expected<double> count_solutions(const Term& query) override;
  double random_unit() override;
  Expected<double> user_function(AtomId name, const std::vector<Term>& args) override;

 private:
  // For internal actions only, through their view (ActionContext, its one friend: it
  // forwards these and nothing else of Agent's private part).
  friend class ActionContext;
  JavaRandom& rng();  // .random and math.random: java.util.Random's sequence
  // Events put aside by .suspend(G) until .resume(G) (Jason's pending events).
  std::vector<Event>& suspended_events() { return state_.suspended_events; }
  std::uint64_t event_sequence() const { return state_.event_sequence; }
  void add_conditional_wait(ConditionalWait wait) {
    state_.conditional_waits.push_back(std::move(wait));
  }
  // Ends a conditional wait on timeout: fails it (or resumes, with an Elapsed argument).
  void time_out_wait(std::uint64_t intention_id, std::uint64_t token);
  // Synchronous asks waiting for their answer, by message id.
  void register_ask(const std::string& message_id, PendingAsk ask) {
    state_.pending_asks[message_id] = ask;
  }

  // Generates the failure event of the intention's current step (Jason's goal deletion).
  void fail_step(const IntentionPtr& intention, Failure failure);
  void queue_goal_state(const Trigger& goal, std::string_view state, const Term& reason);
  // drop_goal's parts by where the goal is and what is done to it (goal_management.cpp).
  int drop_goal_in_events(const Term& goal, DropMode mode, const Term& failed_goal);
  void drop_goal_intention(const IntentionPtr& intention);
  void cut_to_goal(const IntentionPtr& intention, std::size_t depth);
  void succeed_goal_in(const IntentionPtr& intention, std::size_t depth);
  void fail_goal_in(const IntentionPtr& intention, std::size_t depth, const Term& goal,
                    const Term& failed_goal, const Term& fail_annots);

  std::string name_;
  AtomId name_atom_;
  AgentHost& host_;
  const IaRegistry& actions_;
  AgentSettings settings_;
  BeliefBase beliefs_;
  PlanLibrary plans_;
  CycleState state_;  // what the reasoning cycle owns (agent/cycle_state.h)
  ActionContext action_context_{*this};

  std::optional<JavaRandom> rng_;  // seeded on first use from the name (Jason: from the clock)
  bool stopped_ = false;
  std::vector<AgentProgram::Function> functions_;  // register_function (user_functions.cpp)
  std::atomic<bool> scheduled_{false};
};

}  // namespace teamd
