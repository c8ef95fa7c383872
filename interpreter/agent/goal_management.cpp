// Dropping, succeeding and failing goals and intentions (.succeed_goal, .fail_goal,
// .drop_desire, .drop_intention ...), as Jason's Intention.dropGoal does.
#include <algorithm>

#include "agent/agent.h"
#include "agent/reasoning_cycle.h"
#include "logic/unify.h"

namespace teamd {
namespace {

bool goal_matches(const Term& goal, const Trigger& trigger) {
  if (trigger.op != TriggerOp::add || trigger.type != TriggerType::achieve) return false;
  Bindings env;
  env.allocate(var_span(goal) + var_span(trigger.literal));
  return unify(goal, 0, trigger.literal, var_span(goal), env);
}

}  // namespace

void Agent::drop_intention(const IntentionPtr& intention) {
  if (!intention) return;
  intention->state = IntentionState::done;
  ++intention->wait_token;
  state_.intentions.erase(intention->id);
  state_.running.erase(std::remove(state_.running.begin(), state_.running.end(), intention),
                       state_.running.end());
  state_.events.erase(std::remove_if(state_.events.begin(), state_.events.end(),
                                     [&](const Event& e) { return e.intention == intention; }),
                      state_.events.end());
  std::erase_if(state_.suspended_events, [&](const Event& e) { return e.intention == intention; });
  if (state_.atomic == intention) state_.atomic = nullptr;
  if (intention->fork) {
    // A dropped branch no longer counts for its fork point.
    auto join = intention->fork;
    if (!join->done && join->pending > 0) --join->pending;
  }
}

void Agent::succeed_means(const IntentionPtr& intention, std::size_t depth) {
  auto& stack = intention->stack;
  if (depth >= stack.size()) return;
  if (plans_.has_goal_state_plans()) [[unlikely]] {
    goal_state(stack[depth]->trigger, "achieved");
    goal_state(stack[depth]->trigger, "finished");
  }
  while (stack.size() > depth) {
    state_.recycle(std::move(stack.back()));
    stack.pop_back();
  }
  ++intention->wait_token;  // a timer or answer it waited for no longer resumes it
  state_.running.erase(std::remove(state_.running.begin(), state_.running.end(), intention),
                       state_.running.end());
  state_.events.erase(std::remove_if(state_.events.begin(), state_.events.end(),
                                     [&](const Event& e) { return e.intention == intention; }),
                      state_.events.end());
  if (stack.empty()) {
    drop_intention(intention);
    return;
  }
  if (intention == state_.current) return;  // the step running now is done on its return
  stack.back()->advance();                  // the caller's !g
  intention->state = IntentionState::running;
  ReasoningCycle(*this).clear_intention(intention);
  if (intention->state == IntentionState::running) requeue(intention);
}

// Jason's GoalListenerForMetaEvents: the goal's literal with state(S)[reason(R)] added.
void Agent::queue_goal_state(const Trigger& goal, std::string_view state, const Term& reason) {
  if (goal.type == TriggerType::belief || goal.op == TriggerOp::goal_state) return;
  static const AtomId state_functor = intern("state"), reason_functor = intern("reason");
  Term why = Term::structure(reason_functor, {reason.is_nil() ? Term::string("") : reason});
  Term annot = Term::structure(state_functor, {Term::atom(state)}, Term::list({why}));
  Trigger trigger{TriggerOp::goal_state, goal.type,
                  with_annots(goal.literal, add_annot(goal.literal.annots(), annot))};
  if (!plans_.has_candidates(trigger.op, trigger.type, trigger.literal)) return;
  state_.goal_state_events.push_back(Event{std::move(trigger)});
}

void Agent::schedule_hard_deadline(const IntentionPtr& intention, const Term& goal) {
  static const AtomId hard_deadline = intern("hard_deadline");
  double ms = -1;
  for (const Term& annot : list_items(goal.annots()))
    if (annot.is_structure() && annot.functor() == hard_deadline && annot.arity() >= 1 &&
        annot.arg(0).is_number())
      ms = annot.arg(0).number_value();
  if (ms < 0) return;
  const std::uint64_t id = intention ? intention->id : 0;
  const std::size_t depth = intention ? intention->stack.size() : 0;
  host_.after(*this, ms, [goal, id, depth](Agent& agent) {
    // Jason: the goal fails if its intention (at least as deep as then) still has it, or,
    // for !!g, if the agent still desires it.
    bool pursued = false;
    if (id == 0) {
      for (const Event& e : agent.events()) pursued = pursued || goal_matches(goal, e.trigger);
      for (const auto& [other, intention] : agent.intentions())
        for (const auto& means : intention->stack)
          pursued = pursued || goal_matches(goal, means->trigger);
    } else if (IntentionPtr intention = agent.find_intention(id);
               intention && intention->stack.size() >= depth) {
      for (const auto& means : intention->stack)
        pursued = pursued || goal_matches(goal, means->trigger);
      for (const Event& e : agent.events())
        pursued = pursued || (e.intention == intention && goal_matches(goal, e.trigger));
    }
    if (!pursued) return;
    agent.drop_goal(goal, DropMode::fail,
                    Term::list({Term::structure(atoms::error, {Term::atom("deadline_reached")}),
                                Term::structure(atoms::error_msg, {Term::string("")})}));
  });
}

// Jason's dropInEvent: goals not started yet are still events. `fail` turns each into its
// -!g event; `succeed` and `drop` remove it (the intention that posted it goes on, or goes).
int Agent::drop_goal_in_events(const Term& goal, DropMode mode, const Term& failed_goal) {
  int matched = 0;
  for (auto it = state_.events.begin(); it != state_.events.end();) {
    if (!goal_matches(goal, it->trigger)) {
      ++it;
      continue;
    }
    ++matched;
    if (mode == DropMode::fail) {
      goal_state(it->trigger, "failed", Term::atom("drop_by_fail_goal"));
      it->trigger.op = TriggerOp::remove;
      it->trigger.literal = failed_goal;
      ++it;
      continue;
    }
    IntentionPtr waiting = it->intention;
    if (mode == DropMode::succeed && plans_.has_goal_state_plans()) [[unlikely]] {
      // Jason's dropInEvent: the goal is achieved and finished.
      goal_state(it->trigger, "achieved");
      goal_state(it->trigger, "finished");
    }
    it = state_.events.erase(it);
    if (waiting && mode == DropMode::succeed) {
      if (IntendedMeans* top = waiting->top()) top->advance();
      ++waiting->wait_token;
      requeue(waiting);
    } else if (waiting) {
      drop_intention(waiting);
    }
  }
  return matched;
}

// .drop_desire: the whole intention goes, each of its goals dropped and finished.
void Agent::drop_goal_intention(const IntentionPtr& intention) {
  auto& stack = intention->stack;
  if (plans_.has_goal_state_plans()) [[unlikely]]
    for (auto it = stack.rbegin(); it != stack.rend(); ++it)
      if ((*it)->trigger.op == TriggerOp::add) {
        goal_state((*it)->trigger, "dropped");
        goal_state((*it)->trigger, "finished");
      }
  drop_intention(intention);
}

// The intended means from `depth` up leave the intention, which waits for nothing now.
void Agent::cut_to_goal(const IntentionPtr& intention, std::size_t depth) {
  auto& stack = intention->stack;
  while (stack.size() > depth) stack.pop_back();
  ++intention->wait_token;
  state_.running.erase(std::remove(state_.running.begin(), state_.running.end(), intention),
                       state_.running.end());
  state_.events.erase(std::remove_if(state_.events.begin(), state_.events.end(),
                                     [&](const Event& e) { return e.intention == intention; }),
                      state_.events.end());
}

// .succeed_goal of the goal at `depth`: it and what is above it go; the caller's !g step
// is done (the current intention's own step does it on return).
void Agent::succeed_goal_in(const IntentionPtr& intention, std::size_t depth) {
  auto& stack = intention->stack;
  const bool is_current = intention == state_.current;
  if (plans_.has_goal_state_plans()) [[unlikely]] {
    goal_state(stack[depth]->trigger, "achieved");  // Jason's dropIntention: goalFinished
    goal_state(stack[depth]->trigger, "finished");
  }
  cut_to_goal(intention, depth);
  if (stack.empty()) {
    drop_intention(intention);
    return;
  }
  if (!is_current) {
    stack.back()->advance();
    intention->state = IntentionState::running;
    ReasoningCycle(*this).clear_intention(intention);
    if (intention->state == IntentionState::running) requeue(intention);
  }
}

// .fail_goal of the goal at `depth`: it and what is above it go, and the intention handles
// the -!g event of the goal itself, or of a goal below it with a failure plan; with none,
// the intention goes. A failed goal at the bottom of its intention is still handled there
// by its -!g plan (Jason), e.g. !!g[hard_deadline(Ms)].
void Agent::fail_goal_in(const IntentionPtr& intention, std::size_t depth, const Term& goal,
                         const Term& failed_goal, const Term& fail_annots) {
  auto& stack = intention->stack;
  const Trigger dropped_goal = stack[depth]->trigger;
  goal_state(dropped_goal, "failed", Term::atom("drop_by_fail_goal"));
  cut_to_goal(intention, depth);
  const bool goal_has_failure_plan =
      plans_.has_candidates(TriggerOp::remove, TriggerType::achieve, goal);
  bool handled = false;
  if (!stack.empty() || goal_has_failure_plan) {
    if (goal_has_failure_plan) {
      push_event(Event{Trigger{TriggerOp::remove, TriggerType::achieve, failed_goal}, intention,
                       false, stack.size()});
      handled = true;
    } else {
      for (std::size_t d = stack.size(); d-- > 0;) {
        const Trigger& t = stack[d]->trigger;
        if (t.type == TriggerType::achieve && t.op == TriggerOp::add &&
            plans_.has_candidates(TriggerOp::remove, TriggerType::achieve, t.literal)) {
          Term failed = t.literal;
          for (const Term& annot : list_items(fail_annots))
            failed = with_annots(failed, add_annot(failed.annots(), annot));
          push_event(Event{Trigger{TriggerOp::remove, TriggerType::achieve, std::move(failed)},
                           intention, false, d});
          handled = true;
          break;
        }
      }
    }
  }
  if (handled) {
    intention->state = IntentionState::waiting_event;
  } else {
    goal_state(dropped_goal, "finished");
    drop_intention(intention);
  }
}

int Agent::drop_goal(const Term& goal, DropMode mode, const Term& fail_annots) {
  Term failed_goal = goal;
  for (const Term& annot : list_items(fail_annots))
    failed_goal = with_annots(failed_goal, add_annot(failed_goal.annots(), annot));
  int matched = drop_goal_in_events(goal, mode, failed_goal);
  std::vector<IntentionPtr> all;
  for (auto& [id, intention] : state_.intentions) all.push_back(intention);
  for (const IntentionPtr& intention : all) {
    // The lowest intended means for the goal.
    const auto& stack = intention->stack;
    std::size_t lowest = 0;
    while (lowest < stack.size() && !goal_matches(goal, stack[lowest]->trigger)) ++lowest;
    if (lowest == stack.size()) continue;
    ++matched;
    switch (mode) {
      case DropMode::drop:
        drop_goal_intention(intention);
        break;
      case DropMode::succeed:
        succeed_goal_in(intention, lowest);
        break;
      case DropMode::fail:
        fail_goal_in(intention, lowest, goal, failed_goal, fail_annots);
        break;
    }
  }
  return matched;
}

}  // namespace teamd
