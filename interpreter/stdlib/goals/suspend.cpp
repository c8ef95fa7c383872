// .suspend(G), .resume(G), .suspended(G, R): intentions put aside by the program.
#include "agent/agent.h"
#include "logic/unify.h"
#include "stdlib/goals/goals.h"

namespace teamd {
namespace {

bool contains_goal(const Intention& intention, const Term& goal) {
  for (const auto& im : intention.stack) {
    if (im->trigger.type != TriggerType::achieve) continue;
    Bindings env;
    env.allocate(var_span(goal) + var_span(im->trigger.literal));
    if (unify(goal, 0, im->trigger.literal, var_span(goal), env)) return true;
  }
  return false;
}

IaResult suspend(IaCall& call) {
  Agent& agent = call.agent();
  if (call.arity() == 0) {
    if (!call.intention()) return IaResult::fail();
    call.intention()->suspended_by_user = true;
    agent.suspend(*call.intention(), IntentionState::suspended);
    return IaResult::suspend();
  }
  const Term goal = call.arg(0);
  bool suspended_self = false;
  for (const auto& [id, intention] : agent.intentions()) {
    if (!contains_goal(*intention, goal)) continue;
    intention->suspended_by_user = true;
    if (intention.get() == call.intention()) {
      suspended_self = true;
    } else if (intention->state == IntentionState::running) {
      intention->state = IntentionState::suspended;
    }
  }
  if (suspended_self) {
    agent.suspend(*call.intention(), IntentionState::suspended);
    return IaResult::suspend();
  }
  return IaResult::success();
}

IaResult resume(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".resume needs a goal", "wrong_arguments");
  Agent& agent = call.agent();
  const Term goal = call.arg(0);
  std::vector<IntentionPtr> to_resume;
  for (const auto& [id, intention] : agent.intentions())
    if (intention->suspended_by_user && contains_goal(*intention, goal)) to_resume.push_back(intention);
  for (const IntentionPtr& intention : to_resume) {
    intention->suspended_by_user = false;
    if (intention->state != IntentionState::suspended) continue;
    // A .suspend step of its own is done; a suspension from outside just ends.
    IntendedMeans* top = intention->top();
    const Step* step = top ? top->current_step() : nullptr;
    if (step && step->kind == StepKind::internal_action &&
        atom_name(step->term.functor()) == ".suspend") {
      agent.resume(intention->id, intention->wait_token);
    } else {
      agent.requeue(intention);
    }
  }
  return IaResult::success();
}

IaResult suspended(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".suspended needs a goal", "wrong_arguments");
  for (const auto& [id, intention] : call.agent().intentions()) {
    if (!intention->suspended_by_user) continue;
    for (const auto& im : intention->stack)
      if (call.unify_arg(0, im->trigger.literal)) {
        if (call.arity() >= 2) {
          // Jason's reason: what the intention was waiting on when suspended (a .wait).
          const bool waiting = intention->state != IntentionState::suspended &&
                               intention->state != IntentionState::running;
          const Term why = waiting ? wait_reason(*intention) : Term();
          call.unify_arg(1, why.is_nil() ? Term::atom("suspended") : why);
        }
        return IaResult::success();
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
