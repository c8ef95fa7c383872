// The reasoning cycle's rules: sense, deliberate (SelEv, RelPl/ApplPl/SelAppl, AddIM),
// act (SelInt, ExecInt in execute_step.cpp, ClrInt).
#include "agent/reasoning_cycle.h"

#include <algorithm>

#include "logic/arith.h"
#include "logic/unify.h"
#include "program/plan_as_term.h"
#include "terms/term_print.h"

namespace teamd {

void ReasoningCycle::run_once() {
  // sense
  check_mail();
  // Goal-state events of the last cycle and of the tasks just run (Jason runs both at the
  // beginning of the cycle) go first, behind those already queued.
  if (!state_.goal_state_events.empty()) [[unlikely]]
    queue_goal_state_events();
  if (!state_.deferred_messages.empty()) [[unlikely]]
    process_deferred_messages();
  process_message();
  // .wait(+Event) sees the events sense added (a told belief, a percept) before
  // deliberation takes them: an irrelevant belief event is gone by the end of the cycle.
  check_conditional_waits();
  // A sleeping agent wakes on an event sense brought (a percept, +jag_shutting_down): the
  // event comes first, +jag_awaking after it, as in Jason (a message wakes it before sense).
  if (state_.sleeping) check_awaking();
  // deliberate
  for (;;) {
    std::optional<Event> event = select_event();
    if (!event) break;
    if (!event->intention && event->trigger.type == TriggerType::belief &&
        agent_.plans().has_subplans()) [[unlikely]]
      branch_for_update_event(*event);
    bool relevant = false;
    state_.current = event->intention;
    std::optional<Option> option = select_option(*event, relevant);
    if (option) {
      add_intended_means(*event, std::move(*option));
      break;
    }
    const bool discarded = !event->intention && event->trigger.type == TriggerType::belief;
    handle_no_option(*event, relevant);
    if (!discarded) break;  // an irrelevant external event costs no cycle: select another
  }
  state_.current = nullptr;
  if (!branches_.empty()) [[unlikely]] {
    for (const IntentionPtr& branch : branches_) agent_.requeue(branch);
    branches_.clear();
  }
  // act: ClrSatInt (Jason 3's goal conditions) first, as Jason's ProcAct does
  if (state_.goal_conditions) [[unlikely]]
    clear_satisfied_intentions();
  IntentionPtr intention = select_intention();
  if (!intention) {
    check_conditional_waits();
    return;
  }
  state_.current = intention;
  const bool requeue = execute_step(intention);
  if (requeue && intention->state == IntentionState::running) {
    clear_intention(intention);
    if (intention->state == IntentionState::running) state_.running.push_back(intention);
  }
  state_.current = nullptr;
  if (state_.atomic && !state_.atomic->atomic()) state_.atomic = nullptr;
  check_conditional_waits();
}

// Jason's insertMetaEvent: at the front of the queue, after the goal-state events there.
void ReasoningCycle::queue_goal_state_events() {
  auto& events = state_.events;
  std::vector<Event> earlier;
  while (!events.empty() && events.front().trigger.op == TriggerOp::goal_state) {
    earlier.push_back(std::move(events.front()));
    events.pop_front();
  }
  auto& queued = state_.goal_state_events;
  for (auto it = queued.rbegin(); it != queued.rend(); ++it) events.push_front(std::move(*it));
  for (auto it = earlier.rbegin(); it != earlier.rend(); ++it) events.push_front(std::move(*it));
  queued.clear();
}

void ReasoningCycle::check_mail() {
  if (state_.inbox_size.load(std::memory_order_acquire) == 0) return;
  std::vector<Message> messages;
  std::vector<std::function<void(Agent&)>> tasks;
  {
    std::lock_guard lock(state_.inbox_mutex);
    messages.swap(state_.inbox_messages);
    tasks.swap(state_.inbox_tasks);
    state_.inbox_size.store(0, std::memory_order_release);
  }
  for (auto& task : tasks) task(agent_);
  for (auto& m : messages) state_.mailbox.push_back(std::move(m));
}

std::optional<Event> ReasoningCycle::select_event() {
  auto& events = state_.events;
  if (state_.atomic && state_.atomic->state != IntentionState::done) {
    // Every event queued for an intention leaves it waiting (waiting_event) until the event
    // is handled: a running atomic intention has none, and the queue need not be scanned.
    if (state_.atomic->state == IntentionState::running) return std::nullopt;
    // Its events came after it turned atomic (events are in sequence order): skip the
    // older ones by bisection, or every cycle scanned a queue that grows by one a cycle.
    auto from = std::partition_point(events.begin(), events.end(), [&](const Event& e) {
      return e.sequence <= state_.atomic_since;
    });
    auto it = std::find_if(from, events.end(),
                           [&](const Event& e) { return e.intention == state_.atomic; });
    if (it == events.end()) return std::nullopt;
    Event e = std::move(*it);
    events.erase(it);
    return e;
  }
  if (events.empty()) return std::nullopt;
  Event e = std::move(events.front());
  events.pop_front();
  return e;
}

// Jason's selectOptionBB: with a rule select__option(Event, IntentionId, Plan, Unifier) in
// the belief base, an applicable plan is chosen only when the rule holds for it.
bool ReasoningCycle::select_option_rule_holds(const Event& event, const Plan& plan,
                                              const Bindings& env) {
  static const AtomId functor = intern("select__option");
  const Term event_term = trigger_to_term(event.trigger);
  const Term plan_term = resolve(plan_to_term(plan, PlanForm::part), 0, env);
  const double id = event.intention ? static_cast<double>(event.intention->id) : -1.0;
  // One renaming for the whole query, so that the plan's free variables stay distinct.
  const Term query_term =
      resolve(Term::structure(functor, {event_term, Term::number(id), plan_term, Term::nil()}), 0,
              Bindings());
  Bindings query_env;
  query_env.allocate(var_span(query_term));
  Query query(agent_, query_env, query_term, 0, agent_.settings().query_limits);
  return query.next();
}

std::optional<ReasoningCycle::Option> ReasoningCycle::select_option(const Event& event,
                                                                    bool& relevant) {
  static const Term select_rule = Term::structure(
      intern("select__option"), {Term::var(0, atoms::anonymous), Term::var(1, atoms::anonymous),
                                 Term::var(2, atoms::anonymous), Term::var(3, atoms::anonymous)});
  const BeliefSnapshot select_rules = agent_.beliefs().candidates(select_rule);
  selecting_ = select_rules && !select_rules->empty();
  std::unique_ptr<IntendedMeans> means;
  // Jason 3's sub-plans: the plans inside the running plans come first, innermost first.
  if (event.intention && agent_.plans().has_subplans()) [[unlikely]] {
    if (std::optional<Option> scoped = select_scoped_option(event, relevant, means)) return scoped;
  }
  for (const PlanPtr& plan : agent_.plans().candidates(event.trigger))
    if (try_plan(plan, event, nullptr, means, relevant)) return Option{plan, std::move(means)};
  state_.recycle(std::move(means));
  return std::nullopt;
}

// RelPl and ApplPl for one plan: its trigger unifies with the event's and its context
// holds (in `chosen`, the bindings of the plan it is a sub-plan of, when given). On
// success `means` is ready to run the plan.
bool ReasoningCycle::try_plan(const PlanPtr& plan, const Event& event, const Term* chosen,
                              std::unique_ptr<IntendedMeans>& means, bool& relevant) {
  const Term& literal = event.trigger.literal;
  if (!means) {
    means = state_.take_means();
  } else {
    means->env.undo({});
  }
  means->env.allocate(plan->var_count);
  const std::uint32_t event_offset =
      literal.is_ground() ? 0 : means->env.allocate(var_span(literal));
  if (!unify(plan->trigger.literal, 0, literal, event_offset, means->env)) return false;
  if (chosen && !chosen->is_nil() && !inherit_bindings(*chosen, means->env)) return false;
  relevant = true;
  const bool no_context = plan->context.is_atom() && plan->context.atom_id() == atoms::true_;
  if (!no_context) {
    Query context(agent_, means->env, plan->context, 0, agent_.settings().query_limits);
    // With a select__option rule, each solution of the context is an option of its own.
    bool found = context.next();
    while (found && selecting_ && !select_option_rule_holds(event, *plan, means->env))
      found = context.next();
    if (!found) {
      if (context.error())
        agent_.host().output(agent_, "Error in the context of plan " + to_string(plan->label) +
                                         " (" + to_string(plan->pos) +
                                         "): " + context.error()->message);
      return false;
    }
  }
  if (selecting_ && no_context && !select_option_rule_holds(event, *plan, means->env)) return false;
  means->env.clear_trail();
  means->plan = plan;
  means->trigger = event.trigger;
  means->chosen = remembers_bindings(*plan) ? plan_variables(*plan, means->env) : Term();
  means->cursors.push_back(Cursor{Cursor::Kind::plan, plan->body, 0, nullptr, {}, nullptr});
  return true;
}

namespace {

// Jason's tail-recursion optimisation: `+!g <- ...; !g.` replaces the finished caller
// instead of growing the stack, when the caller's result can no longer change.
bool try_tail_call(Agent& agent, CycleState& state, Intention& intention, IntendedMeans& callee,
                   const Event& event) {
  IntendedMeans* top = intention.top();
  if (!top || !top->plan || top->plan->atomic) return false;
  if (intention.fork && intention.stack.size() <= intention.fork_depth) return false;
  const Trigger& caller = top->plan->trigger;
  if (caller.op != TriggerOp::add || caller.type != TriggerType::achieve) return false;
  if (event.trigger.op != TriggerOp::add || event.trigger.type != TriggerType::achieve)
    return false;
  if (top->handles_failure_at) return false;
  // A goal condition or sub-plans of the caller must outlive its last step.
  if (!top->plan->goal_condition.is_nil() || !top->plan->subplans.empty()) return false;
  const Term& a = top->trigger.literal;
  const Term& b = event.trigger.literal;
  if (a.functor() != b.functor() || a.arity() != b.arity()) return false;
  if (!top->at_last_step()) return false;
  if (top->returns_bindings) {
    // The caller below waits for this goal's result: keep it, if it can no longer change.
    Term result = top->return_literal ? *top->return_literal
                                      : resolve(top->plan->trigger.literal, 0, top->env);
    if (!result.is_ground()) return false;
    callee.return_literal = std::move(result);
  }
  callee.returns_bindings = top->returns_bindings;
  if (agent.plans().has_goal_state_plans()) [[unlikely]] {
    agent.goal_state(top->trigger, "achieved");
    agent.goal_state(top->trigger, "finished");
  }
  state.recycle(std::move(intention.stack.back()));
  intention.stack.pop_back();
  return true;
}

// The caller's goal step with each arithmetic expression a fresh variable (slots from
// `next`): the finished goal's result binds the step's variables without evaluating the
// expressions again (Jason evaluates `!g(math.random(10))` once, when it posts the goal).
Term goal_step_without_exprs(const Term& t, std::uint32_t& next) {
  if (is_arithmetic_expr(t)) return Term::var(next++, atoms::anonymous);
  if (!t.has_expr()) return t;
  if (t.is_structure()) {
    std::vector<Term> args;
    args.reserve(t.arity());
    for (const Term& a : t.args()) args.push_back(goal_step_without_exprs(a, next));
    return Term::structure(t.functor(), std::move(args), goal_step_without_exprs(t.annots(), next),
                           t.negated());
  }
  if (t.is_cons())
    return Term::cons(goal_step_without_exprs(t.head(), next),
                      goal_step_without_exprs(t.tail(), next));
  return t;
}

std::uint32_t count_arithmetic_exprs(const Term& t) {
  if (is_arithmetic_expr(t)) return 1;
  if (!t.has_expr()) return 0;
  std::uint32_t n = 0;
  if (t.is_structure()) {
    for (const Term& a : t.args()) n += count_arithmetic_exprs(a);
    n += count_arithmetic_exprs(t.annots());
  } else if (t.is_cons()) {
    n += count_arithmetic_exprs(t.head()) + count_arithmetic_exprs(t.tail());
  }
  return n;
}

}  // namespace

void ReasoningCycle::add_intended_means(Event& event, Option option) {
  std::unique_ptr<IntendedMeans> means = std::move(option.means);
  means->returns_bindings = event.returns_bindings;
  means->handles_failure_at = event.failure_depth;
  if (!event.intention && state_.intentions.size() >= agent_.settings().max_intentions)
      [[unlikely]] {
    refuse_new_intention(event, *option.plan, std::move(means));
    return;
  }
  if (!option.plan->goal_condition.is_nil()) state_.goal_conditions = true;
  if (agent_.plans().has_goal_state_plans() && event.trigger.op == TriggerOp::add &&
      event.trigger.type == TriggerType::achieve) [[unlikely]]
    agent_.goal_state(event.trigger, "executing");
  IntentionPtr intention = event.intention;
  if (!intention) {
    intention = state_.new_intention();
    intention->stack.push_back(std::move(means));
    agent_.requeue(intention);
  } else if (!push_on_intention(intention, std::move(means), event)) {
    return;
  }
  if (option.plan->atomic) {
    state_.atomic = intention;
    state_.atomic_since = state_.event_sequence;
  }
}

// max_intentions reached: checked again where the intention is made (issue 14): events
// queued while the agent was under the limit (`!!g` behind an atomic intention, achieve
// messages) each became one more intention, 200 of a limit of 50.
void ReasoningCycle::refuse_new_intention(const Event& event, const Plan& plan,
                                          std::unique_ptr<IntendedMeans> means) {
  agent_.print("Error: event " + to_string(event.trigger) + " dropped, plan " +
               to_string(plan.label) + " (" + to_string(plan.pos) + ") not started: more than " +
               std::to_string(agent_.settings().max_intentions) + " intentions (max_intentions)");
  agent_.host().budget_exceeded(agent_, intern("intention_limit"));
  state_.recycle(std::move(means));
}

// The means on top of the event's intention (a tail call replaces its caller), within
// max_intention_depth; false when the intention failed or went instead.
bool ReasoningCycle::push_on_intention(const IntentionPtr& intention,
                                       std::unique_ptr<IntendedMeans> means, Event& event) {
  if (agent_.settings().tail_recursion) try_tail_call(agent_, state_, *intention, *means, event);
  const std::size_t limit = agent_.settings().max_intention_depth;
  if (intention->stack.size() >= limit) {
    if (!event.failure_depth || *event.failure_depth >= intention->stack.size()) {
      intention->state = IntentionState::running;
      state_.current = intention;
      generate_goal_deletion(intention, Failure{intern("intention_too_deep"),
                                                "more than " + std::to_string(limit) +
                                                    " nested goals in one intention",
                                                {}});
      return false;
    }
    if (!make_room_for_failure_plan(intention, event)) return false;
  }
  intention->stack.push_back(std::move(means));
  agent_.requeue(intention);
  return true;
}

// A -!g plan on a full intention: the goals above g failed and can never resume (they are
// popped when the failure plan ends), so they go now and the plan runs; pushing it on the
// full stack failed with intention_too_deep again, for ever (issue 14). False when g itself
// is beyond the limit: the intention is dropped, nothing can run.
bool ReasoningCycle::make_room_for_failure_plan(const IntentionPtr& intention, const Event& event) {
  auto& stack = intention->stack;
  while (stack.size() > *event.failure_depth + 1) {
    state_.recycle(std::move(stack.back()));
    stack.pop_back();
  }
  const std::size_t limit = agent_.settings().max_intention_depth;
  if (stack.size() <= limit) return true;
  agent_.print("Error: intention " + std::to_string(intention->id) + " dropped: more than " +
               std::to_string(limit) + " nested goals, no room for " + to_string(event.trigger));
  agent_.drop_intention(intention);
  return false;
}

IntentionPtr ReasoningCycle::select_intention() {
  auto& running = state_.running;
  if (state_.atomic) {
    auto it = std::find(running.begin(), running.end(), state_.atomic);
    if (it != running.end()) {
      IntentionPtr intention = *it;
      running.erase(it);
      return intention;
    }
    if (state_.atomic->state != IntentionState::done) return nullptr;
    state_.atomic = nullptr;
  }
  while (!running.empty()) {
    IntentionPtr intention = std::move(running.front());
    running.pop_front();
    if (intention->state == IntentionState::running) return intention;
  }
  return nullptr;
}

void ReasoningCycle::clear_intention(const IntentionPtr& intention) {
  auto& stack = intention->stack;
  for (;;) {
    if (stack.empty()) {
      intention->state = IntentionState::done;
      state_.intentions.erase(intention->id);
      return;
    }
    if (!stack.back()->finished()) return;
    if (stack.back()->plan && !stack.back()->plan->goal_condition.is_nil()) [[unlikely]] {
      // Jason 3: a body that ends before its goal condition holds leaves the intention
      // waiting for the condition (clear_satisfied_intentions ends the goal).
      intention->state = IntentionState::waiting_goal_condition;
      return;
    }
    std::unique_ptr<IntendedMeans> done = std::move(stack.back());
    stack.pop_back();
    if (agent_.plans().has_goal_state_plans()) [[unlikely]] {
      if (done->trigger.type != TriggerType::belief) {
        agent_.goal_state(done->trigger, "achieved");
        agent_.goal_state(done->trigger, "finished");
      }
    }
    if (intention->fork && stack.size() < intention->fork_depth) {
      finish_fork_branch(intention);
      return;
    }
    if (done->handles_failure_at) {
      while (stack.size() > *done->handles_failure_at) stack.pop_back();
    }
    if (stack.empty()) {  // the intention's last means goes back to the pool as well
      state_.recycle(std::move(done));
      continue;
    }
    IntendedMeans& caller = *stack.back();
    if (done->returns_bindings || done->handles_failure_at) {
      Term result = done->return_literal ? *done->return_literal
                                         : resolve(done->plan->trigger.literal, 0, done->env);
      if (const Step* step = caller.current_step()) {
        const std::uint32_t span = var_span(result);
        const std::uint32_t offset = span ? caller.env.allocate(span) : 0;
        if (step->term.has_expr()) [[unlikely]] {
          std::uint32_t next = caller.env.allocate(count_arithmetic_exprs(step->term));
          unify(goal_step_without_exprs(step->term, next), 0, result, offset, caller.env);
        } else {
          unify(step->term, 0, result, offset, caller.env);
        }
      }
      caller.advance();
    }
    state_.recycle(std::move(done));
  }
}

}  // namespace teamd
