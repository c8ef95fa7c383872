// .succeed_goal(G), .fail_goal(G), .drop_desire(G), .drop_intention(G),
// .drop_all_desires, .drop_all_intentions, .drop_event(E), .drop_all_events,
// .drop_future_intention(G).
#include <algorithm>

#include "agent/action_context.h"
#include "logic/unify.h"
#include "stdlib/goals/goals.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

IaResult drop_with(IaCall& call, DropMode mode) {
  if (call.arity() < 1) return IaResult::error("a goal is needed", "wrong_arguments");
  call.agent().drop_goal(call.arg(0), mode);
  return IaResult::success();
}

// Jason empties its queues of intentions (running, pending, waiting for actions) and the
// events of intentions; the intention running the action is in none of them and goes on.
IaResult drop_all_intentions(IaCall& call) {
  ActionContext& agent = call.agent();
  std::vector<IntentionPtr> all;
  for (const auto& [id, i] : agent.intentions()) all.push_back(i);
  for (const IntentionPtr& i : all)
    if (i.get() != call.intention()) agent.drop_intention(i);
  return IaResult::success();
}

IaResult drop_all_events(IaCall& call) {
  auto& events = call.agent().events();
  events.erase(
      std::remove_if(events.begin(), events.end(), [](const Event& e) { return !e.intention; }),
      events.end());
  return IaResult::success();
}

// Jason's drop_event: every +!D event that unifies with D leaves the queue (events only:
// intentions with the goal stay; no event is generated).
IaResult drop_event(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".drop_event needs a goal", "wrong_arguments");
  const Term goal = call.arg(0);
  const std::uint32_t goal_span = var_span(goal);
  auto& events = call.agent().events();
  events.erase(
      std::remove_if(events.begin(), events.end(),
                     [&](const Event& e) {
                       if (e.trigger.op != TriggerOp::add || e.trigger.type != TriggerType::achieve)
                         return false;
                       Bindings env;
                       env.allocate(goal_span + var_span(e.trigger.literal));
                       return unify(goal, 0, e.trigger.literal, goal_span, env);
                     }),
      events.end());
  return IaResult::success();
}

// Jason's drop_future_intention: the +!G events go (as .drop_event), and so does every
// intention whose top plan has a !G or !!G step (anywhere in its outer body) unifying with G.
IaResult drop_future_intention(IaCall& call) {
  if (call.arity() != 1)
    return IaResult::error("Wrong number of arguments for internal action 'drop_future_intention'",
                           "wrong_arguments");
  const Term goal = call.arg(0);
  if (!goal.is_literal())
    return IaResult::error(
        "Wrong argument for internal action 'drop_future_intention': first argument '" +
            to_string(goal) + "' must be a literal",
        "wrong_arguments");
  drop_event(call);
  ActionContext& agent = call.agent();
  std::vector<IntentionPtr> doomed;
  for (const auto& [id, intention] : agent.intentions()) {
    IntendedMeans* top = intention->top();
    if (!top || !top->plan || !top->plan->body) continue;
    for (const Step& step : *top->plan->body) {
      if (step.kind != StepKind::achieve && step.kind != StepKind::achieve_new_focus) continue;
      Bindings env = top->env;
      const std::uint32_t offset = env.allocate(var_span(goal));
      if (unify(step.term, 0, goal, offset, env)) {
        doomed.push_back(intention);
        break;
      }
    }
  }
  IntentionPtr self;
  for (const IntentionPtr& i : doomed) {
    if (i.get() == call.intention())
      self = i;
    else
      agent.drop_intention(i);
  }
  if (self) agent.drop_intention(self);
  return IaResult::success();
}

}  // namespace

void register_drop_goal(IaRegistry& registry) {
  registry.add(".drop_future_intention", drop_future_intention);
  registry.add(".succeed_goal", [](IaCall& c) { return drop_with(c, DropMode::succeed); });
  registry.add(".fail_goal", [](IaCall& c) { return drop_with(c, DropMode::fail); });
  registry.add(".drop_desire", [](IaCall& c) { return drop_with(c, DropMode::drop); });
  registry.add(".drop_intention", [](IaCall& c) {
    if (c.arity() == 0) {
      if (c.intention())
        if (IntentionPtr self = c.agent().find_intention(c.intention()->id))
          c.agent().drop_intention(self);
      return IaResult::success();
    }
    return drop_with(c, DropMode::drop);
  });
  registry.add(".drop_all_desires", [](IaCall& c) {
    drop_all_events(c);
    return drop_all_intentions(c);
  });
  registry.add(".drop_all_intentions", drop_all_intentions);
  registry.add(".drop_event", drop_event);
  registry.add(".drop_all_events", drop_all_events);
}

}  // namespace teamd
