// Jason 3's sub-plans and goal conditions (Jason(ER)): the scoped search for the plans of
// an intention's events, the branches that run a sub-plan for an external belief event
// (e-plans), and the ClrSatInt rule that ends goals whose condition `<: C` holds.
#include <vector>

#include "agent/reasoning_cycle.h"
#include "logic/unify.h"
#include "terms/annotated_var.h"

namespace teamd {
namespace {

const AtomId vars_functor = intern("$vars");

// `$vars(V0, ..., Vn-1)`: the first n variables of a plan's bindings.
Term vars_pattern(std::uint32_t n) {
  std::vector<Term> vars;
  vars.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) vars.push_back(Term::var(i, atoms::anonymous));
  return Term::structure(vars_functor, std::move(vars));
}

// Whether the plan's trigger can match the event's (same operator, type, functor, arity),
// as the plan library's index tells for the plans of the file.
bool same_key(const Trigger& plan, const Trigger& event) {
  if (plan.op != event.op || plan.type != event.type) return false;
  if (is_var_literal(plan.literal)) return true;
  return plan.literal.functor() == event.literal.functor() &&
         plan.literal.arity() == event.literal.arity() &&
         plan.literal.negated() == event.literal.negated();
}

bool encloses(const Plan& outer, const Plan* inner) {
  for (const PlanPtr& p : outer.subplans)
    if (p.get() == inner) return true;
  return false;
}

// A plan library of Jason's scopes: the sub-plans of `plan`, chosen with `means`' bindings.
struct Scope {
  const Plan* plan;
  const IntendedMeans* means;
};

// The scopes of an intention's event, innermost first (Jason's getPLForIM and its father
// chain): the top plan's sub-plans, then those of each plan that encloses it, found down
// the stack (a sub-plan runs above the plan it belongs to); an e-plan's branch goes on
// down its g-intention from the g-plan.
std::vector<Scope> scopes_of(const Intention& intention) {
  std::vector<Scope> out;
  const Intention* in = &intention;
  if (in->stack.empty()) return out;
  std::size_t d = in->stack.size() - 1;
  const Plan* current = in->stack[d]->plan.get();
  if (!current) return out;
  if (!current->subplans.empty()) out.push_back({current, in->stack[d].get()});
  for (;;) {
    while (d-- > 0) {
      const IntendedMeans& below = *in->stack[d];
      if (below.plan && encloses(*below.plan, current)) {
        out.push_back({below.plan.get(), &below});
        current = below.plan.get();
      }
    }
    const std::shared_ptr<Intention> g = in->g_intention.lock();
    if (!g || !in->g_goal) break;
    in = g.get();
    d = std::min(in->g_depth + 1, in->stack.size());
  }
  return out;
}

}  // namespace

Term plan_variables(const Plan& plan, const Bindings& env) {
  return resolve(vars_pattern(plan.var_count), 0, env);
}

bool inherit_bindings(const Term& chosen, Bindings& env) {
  const std::uint32_t span = var_span(chosen);
  const std::uint32_t offset = span ? env.allocate(span) : 0;
  return unify(vars_pattern(static_cast<std::uint32_t>(chosen.arity())), 0, chosen, offset, env);
}

std::optional<ReasoningCycle::Option> ReasoningCycle::select_scoped_option(
    const Event& event, bool& relevant, std::unique_ptr<IntendedMeans>& means) {
  for (const Scope& scope : scopes_of(*event.intention))
    for (const PlanPtr& plan : scope.plan->subplans)
      if (same_key(plan->trigger, event.trigger) &&
          try_plan(plan, event, &scope.means->chosen, means, relevant))
        return Option{plan, std::move(means)};
  return std::nullopt;
}

bool ReasoningCycle::has_scoped_plan(const Intention& intention, const Trigger& trigger) {
  for (const Scope& scope : scopes_of(intention))
    for (const PlanPtr& plan : scope.plan->subplans)
      if (same_key(plan->trigger, trigger)) return true;
  return false;
}

// Jason's SelEv for JasonER: for each intention (not itself a branch), the first intended
// means from the top with an applicable sub-plan for the event, in its current bindings,
// gets a branch running that sub-plan. The event itself goes on to the agent's plans.
void ReasoningCycle::branch_for_update_event(const Event& event) {
  std::vector<IntentionPtr> interested;
  for (const auto& [id, intention] : state_.intentions)
    if (!intention->g_goal && intention->state != IntentionState::done)
      interested.push_back(intention);
  for (const IntentionPtr& intention : interested) {
    const auto& stack = intention->stack;
    bool branched = false;
    for (std::size_t d = stack.size(); d-- > 0 && !branched;) {
      const IntendedMeans& im = *stack[d];
      if (!im.plan || im.plan->subplans.empty()) continue;
      const Term current = plan_variables(*im.plan, im.env);
      for (const PlanPtr& plan : im.plan->subplans) {
        if (!same_key(plan->trigger, event.trigger)) continue;
        std::unique_ptr<IntendedMeans> means;
        bool relevant = false;
        if (!try_plan(plan, event, &current, means, relevant)) {
          state_.recycle(std::move(means));
          continue;
        }
        IntentionPtr branch = state_.new_intention();
        branch->g_intention = intention;
        branch->g_depth = d;
        branch->g_goal = stack.back()->trigger;
        branch->stack.push_back(std::move(means));
        branch->state = IntentionState::waiting_event;
        branches_.push_back(std::move(branch));  // Jason queues its event: after this cycle's
        branched = true;
        break;
      }
    }
  }
}

void ReasoningCycle::clear_satisfied_intentions() {
  bool conditions = false;
  std::vector<std::pair<IntentionPtr, std::size_t>> satisfied;
  for (const auto& [id, intention] : state_.intentions) {
    const auto& stack = intention->stack;
    for (std::size_t d = 0; d < stack.size(); ++d) {
      const IntendedMeans& means = *stack[d];
      if (!means.plan || means.plan->goal_condition.is_nil()) continue;
      const Term& condition = means.plan->goal_condition;
      if (condition.is_atom() && condition.atom_id() == atoms::false_) continue;  // never holds
      conditions = true;
      Bindings env;
      env.allocate(means.plan->var_count);
      if (!means.chosen.is_nil() && !inherit_bindings(means.chosen, env)) continue;
      Query query(agent_, env, condition, 0, agent_.settings().query_limits);
      if (query.next()) {
        satisfied.emplace_back(intention, d);  // the lowest: what is above it goes with it
        break;
      }
    }
  }
  if (!conditions) state_.goal_conditions = false;  // Jason stops checking until the next
  for (const auto& [intention, depth] : satisfied) agent_.succeed_means(intention, depth);
}

}  // namespace teamd
