// Relevant plans for .relevant_plans, .relevant_plan, .list_plans and askHow.
#include "agent/relevant_plans.h"

#include "logic/unify.h"
#include "terms/annotated_var.h"

namespace teamd {

std::vector<PlanPtr> relevant_plans_of(const PlanLibrary& plans, const Trigger& trigger) {
  std::vector<PlanPtr> out;
  const bool any = is_var_literal(trigger.literal);
  const std::vector<PlanPtr>& candidates = any ? plans.all() : plans.candidates(trigger);
  for (const PlanPtr& plan : candidates) {
    if (plan->trigger.op != trigger.op || plan->trigger.type != trigger.type) continue;
    // The given trigger's annotations a subset of the plan's (Jason's relevant_plans
    // unifies the trigger with the plan's): {+!goto(_,_)} finds +!goto(X,Y)[source(A)].
    Bindings env;
    env.allocate(plan->var_count + var_span(trigger.literal));
    if (unify(trigger.literal, plan->var_count, plan->trigger.literal, 0, env)) out.push_back(plan);
  }
  return out;
}

}  // namespace teamd
