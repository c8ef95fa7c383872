// .done and .done(G) (Jason 3, for goal conditions and sub-plans): the goal is achieved, in
// the caller's intention only. With no argument the goal is the caller's current one (in
// an e-plan's branch, the goal its g-intention pursued when the branch was made).
#include <algorithm>

#include "agent/action_context.h"
#include "logic/unify.h"
#include "stdlib/goals/goals.h"

namespace teamd {
namespace {

bool same_goal(const Trigger& goal, const Trigger& t) {
  if (goal.op != t.op || goal.type != t.type) return false;
  Bindings env;
  const std::uint32_t span = var_span(goal.literal);
  env.allocate(span + var_span(t.literal));
  return unify(goal.literal, 0, t.literal, span, env);
}

// The lowest intended means of `intention` pursuing `goal`, or none.
std::optional<std::size_t> depth_of(const Intention& intention, const Trigger& goal) {
  for (std::size_t d = 0; d < intention.stack.size(); ++d)
    if (same_goal(goal, intention.stack[d]->trigger)) return d;
  return std::nullopt;
}

IaResult done(IaCall& call) {
  if (call.arity() > 1)
    return IaResult::error("Wrong number of arguments for internal action 'done'",
                           "wrong_arguments");
  if (call.arity() == 1 && !call.arg(0).is_literal())
    return IaResult::error("first argument must be a literal", "wrong_arguments");
  ActionContext& agent = call.agent();
  Intention* self = call.intention();
  if (!self || !self->top()) return IaResult::success();
  const IntentionPtr current = agent.find_intention(self->id);
  if (!current) return IaResult::success();
  Trigger goal = call.arity() == 1 ? Trigger{TriggerOp::add, TriggerType::achieve, call.arg(0)}
                 : self->g_goal    ? *self->g_goal
                                   : self->top()->trigger;
  if (self->g_goal) {
    // An e-plan: the goal is achieved in the g-intention, which goes on; the branch ends.
    if (const IntentionPtr g = self->g_intention.lock())
      if (std::optional<std::size_t> d = depth_of(*g, goal)) agent.succeed_means(g, *d);
    agent.drop_intention(current);
    return IaResult::success();
  }
  const std::optional<std::size_t> d = depth_of(*current, goal);
  if (!d) return IaResult::success();
  // The goal's e-plan branches end with it.
  std::vector<IntentionPtr> branches;
  for (const auto& [id, other] : agent.intentions())
    if (other->g_goal && other->g_intention.lock() == current) branches.push_back(other);
  for (const IntentionPtr& branch : branches) agent.drop_intention(branch);
  agent.succeed_means(current, *d);
  return IaResult::success();
}

}  // namespace

void register_done(IaRegistry& registry) { registry.add(".done", done); }

}  // namespace teamd
