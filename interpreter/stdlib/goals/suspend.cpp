// .suspend(G), .resume(G), .suspended(G, R): intentions and goal events put aside by the
// program, with the goal-state events Jason's meta-event listener gives for them
// (^!g[state(suspended)[reason(suspend_ia)]], resumed[reason(resume_ia)], then executing
// or, for an intention still in a .wait, waiting again).
#include <algorithm>
#include <string>

#include "agent/action_context.h"
#include "logic/unify.h"
#include "stdlib/goals/goals.h"

namespace teamd {
namespace {

bool unifies_goal(const Term& goal, const Term& literal) {
  Bindings env;
  env.allocate(var_span(goal) + var_span(literal));
  return unify(goal, 0, literal, var_span(goal), env);
}

bool contains_goal(const Intention& intention, const Term& goal) {
  for (const auto& im : intention.stack)
    if (im->trigger.type == TriggerType::achieve && unifies_goal(goal, im->trigger.literal))
      return true;
  return false;
}

// Jason's suspend: an event of the goal itself (a !!g not started yet) or of an intention
// that has it.
bool event_has_goal(const Event& e, const Term& goal) {
  if (e.trigger.op == TriggerOp::add && e.trigger.type == TriggerType::achieve &&
      unifies_goal(goal, e.trigger.literal))
    return true;
  return e.intention && contains_goal(*e.intention, goal);
}

bool waits(IntentionState state) {
  switch (state) {
    case IntentionState::waiting_timer:
    case IntentionState::waiting_condition:
    case IntentionState::waiting_message:
    case IntentionState::waiting_join:
    case IntentionState::waiting_goal_condition:
      return true;
    default:
      return false;
  }
}

const Term& suspend_reason() {
  static const Term reason = Term::atom("suspend_ia");
  return reason;
}

const Term& resume_reason() {
  static const Term reason = Term::atom("resume_ia");
  return reason;
}

IaResult suspend(IaCall& call) {
  ActionContext& agent = call.agent();
  if (call.arity() == 0) {
    if (!call.intention()) return IaResult::fail();
    call.intention()->suspended_by_user = true;
    agent.suspend(*call.intention(), IntentionState::suspended, suspend_reason());
    return IaResult::suspend();
  }
  const Term goal = call.arg(0);
  const Trigger goal_trigger{TriggerOp::add, TriggerType::achieve, goal};
  bool suspended_self = false;
  for (const auto& [id, intention] : agent.intentions()) {
    if (!contains_goal(*intention, goal)) continue;
    intention->suspended_by_user = true;
    const IntendedMeans* top = intention->top();
    if (intention.get() == call.intention()) {
      suspended_self = true;
    } else if (waits(intention->state)) {
      // Jason: already pending (a .wait): the goal as given is suspended, the wait goes on.
      agent.goal_state(goal_trigger, "suspended", suspend_reason());
    } else if (intention->state == IntentionState::running ||
               intention->state == IntentionState::waiting_action) {
      if (intention->state == IntentionState::running) intention->state = IntentionState::suspended;
      if (top) agent.goal_state(top->trigger, "suspended", suspend_reason());
    }
  }
  // Goals not started yet, and the events intentions wait on, go aside until .resume.
  auto& events = agent.events();
  for (auto it = events.begin(); it != events.end();) {
    if (!event_has_goal(*it, goal)) {
      ++it;
      continue;
    }
    if (it->intention) it->intention->suspended_by_user = true;
    agent.goal_state(it->trigger, "suspended", suspend_reason());
    agent.suspended_events().push_back(std::move(*it));
    it = events.erase(it);
  }
  if (suspended_self) {
    agent.suspend(*call.intention(), IntentionState::suspended, suspend_reason());
    return IaResult::suspend();
  }
  return IaResult::success();
}

IaResult resume(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".resume needs a goal", "wrong_arguments");
  ActionContext& agent = call.agent();
  // Jason walks its pending intentions, a ConcurrentHashMap keyed "suspended-self-<id>" (a
  // .suspend of the intention's own) or "suspended-<id>", in that map's order, and matches
  // the goal in the caller's unifier: the bindings of one match hold for the next, so
  // `.resume(g(_))` resumes the intentions of the first match's g(1) only (as the queued
  // singleton pattern of Jason's manual relies on), and G stays bound after the action.
  std::vector<std::pair<std::uint32_t, IntentionPtr>> pending;
  for (const auto& [id, intention] : agent.intentions()) {
    if (!intention->suspended_by_user || intention->state == IntentionState::waiting_event)
      continue;
    IntendedMeans* top = intention->top();
    const Step* step = top ? top->current_step() : nullptr;
    const bool self = intention->state == IntentionState::suspended && step &&
                      step->kind == StepKind::internal_action &&
                      atom_name(step->term.functor()) == ".suspend";
    const std::string key = (self ? "suspended-self-" : "suspended-") + std::to_string(id);
    std::uint32_t h = 0;
    for (const unsigned char c : key) h = 31u * h + c;
    pending.emplace_back((h ^ (h >> 16)) & 0x7fffffffu, intention);
  }
  std::uint32_t capacity = 16;
  while (pending.size() > capacity * 3 / 4) capacity *= 2;
  for (auto& [hash, intention] : pending) hash &= capacity - 1;
  std::stable_sort(pending.begin(), pending.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<IntentionPtr> to_resume;
  for (const auto& [bucket, intention] : pending) {
    for (auto it = intention->stack.rbegin(); it != intention->stack.rend(); ++it) {
      const Trigger& t = (*it)->trigger;
      if (t.op == TriggerOp::add && t.type == TriggerType::achieve &&
          call.unify_arg(0, t.literal)) {
        to_resume.push_back(intention);
        break;
      }
    }
  }
  const Term goal = call.arg(0);
  for (const IntentionPtr& intention : to_resume) {
    intention->suspended_by_user = false;
    IntendedMeans* top = intention->top();
    if (top) agent.goal_state(top->trigger, "resumed", resume_reason());
    if (intention->state != IntentionState::suspended) {
      // Still in its .wait (or action): it waits on, as Jason says again.
      if (top && waits(intention->state))
        agent.goal_state(top->trigger, "waiting", wait_reason(*intention));
      continue;
    }
    // A .suspend step of its own is done; a suspension from outside just ends.
    const Step* step = top ? top->current_step() : nullptr;
    if (step && step->kind == StepKind::internal_action &&
        atom_name(step->term.functor()) == ".suspend") {
      agent.resume(intention->id, intention->wait_token);  // says executing
    } else {
      if (top) agent.goal_state(top->trigger, "executing");
      agent.requeue(intention);
    }
  }
  // Suspended events go back in the queue (their goals pending again).
  auto& aside = agent.suspended_events();
  std::vector<Event> back;
  for (auto it = aside.begin(); it != aside.end();) {
    if (!event_has_goal(*it, goal)) {
      ++it;
      continue;
    }
    if (it->intention) {
      it->intention->suspended_by_user = false;
      if (const IntendedMeans* top = it->intention->top())
        agent.goal_state(top->trigger, "resumed", resume_reason());
    } else {
      agent.goal_state(it->trigger, "resumed", resume_reason());
    }
    back.push_back(std::move(*it));
    it = aside.erase(it);
  }
  for (Event& e : back) agent.push_event(std::move(e));
  return IaResult::success();
}

// Jason's .suspended: an intention that has the goal and is not running: the reason it
// waits (`act` for an action, its .wait, suspend_ia when .suspend stopped it).
IaResult suspended(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".suspended needs a goal", "wrong_arguments");
  for (const auto& [id, intention] : call.agent().intentions()) {
    Term why;
    if (intention->state == IntentionState::waiting_action) {
      why = Term::atom("act");
    } else if (intention->state == IntentionState::suspended) {
      why = suspend_reason();
    } else if (intention->state == IntentionState::waiting_goal_condition) {
      why = Term::atom("wait_goal_condition");
    } else if (waits(intention->state)) {
      why = wait_reason(*intention);
    } else {
      continue;
    }
    for (const auto& im : intention->stack) {
      if (im->trigger.type != TriggerType::achieve || !call.unify_arg(0, im->trigger.literal))
        continue;
      if (call.arity() < 2) return IaResult::success();
      return call.unify_arg(1, why.is_nil() ? suspend_reason() : why) ? IaResult::success()
                                                                      : IaResult::fail();
    }
  }
  return IaResult::fail();
}

}  // namespace

void register_suspend(IaRegistry& registry) {
  registry.add(".suspend", suspend);
  registry.add(".resume", resume);
  registry.add(".suspended", suspended);
}

}  // namespace teamd
