// .add_plan(P[, Source[, begin|end]]), .remove_plan(Label[, Source]),
// .relevant_plans(Trigger, Plans[, Labels]), .plan_label(Plan, Label), .list_plans.
#include "agent/agent.h"
#include "agent/plan_text.h"
#include "logic/unify.h"
#include "stdlib/plans/plans.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term source_term(const Term& t) { return Term::structure(atoms::source, {t}); }

IaResult add_plan(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".add_plan needs a plan", "wrong_arguments");
  Agent& agent = call.agent();
  const Term what = call.arg(0);
  const Term source = call.arity() >= 2 ? call.arg(1) : Term::atom(atoms::self);
  const bool at_beginning = call.arity() >= 3 && call.arg(2).is_atom() &&
                            atom_name(call.arg(2).atom_id()) == "begin";
  // .add_plan(P, Agent) stores plans as coming from another agent: only from trusted ones.
  if (source.is_atom() && source.atom_id() != atoms::self && source.atom_id() != agent.name_atom() &&
      !agent.settings().trusts_plans_from(atom_name(source.atom_id()))) {
    agent.host().output(agent, "refused plans from " + std::string(atom_name(source.atom_id())) +
                                   " (.add_plan): not a trusted plan source");
    return IaResult::fail(Failure{intern("plan_refused"),
                                  "plans from " + std::string(atom_name(source.atom_id())) +
                                      " are not trusted",
                                  {}});
  }
  std::vector<Term> items = what.is_list() ? list_items(what) : std::vector<Term>{what};
  for (const Term& item : items) {
    auto plan = plan_from_term(item);
    if (!plan) return IaResult::error(plan.error().message);
    auto added = agent.plans().add(*plan, at_beginning, {source_term(source)});
    if (!added) return IaResult::error(added.error().message);
  }
  return IaResult::success();
}

IaResult remove_plan(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".remove_plan needs a label", "wrong_arguments");
  const Term what = call.arg(0);
  const Term source = call.arity() >= 2 ? call.arg(1) : Term::atom(atoms::self);
  std::vector<Term> items = what.is_list() ? list_items(what) : std::vector<Term>{what};
  for (const Term& item : items) call.agent().plans().remove(label_from_term(item), source_term(source));
  return IaResult::success();
}

IaResult relevant_plans(IaCall& call) {
  if (call.arity() < 2) return IaResult::error(".relevant_plans needs 2 arguments", "wrong_arguments");
  auto trigger = trigger_from_term(call.arg(0));
  if (!trigger) return IaResult::error(trigger.error().message, "wrong_arguments");
  std::vector<Term> plans;
  std::vector<Term> labels;
  for (const PlanPtr& plan : call.agent().plans().candidates(*trigger)) {
    Bindings env;
    env.allocate(plan->var_count + var_span(trigger->literal));
    if (!unify(plan->trigger.literal, 0, trigger->literal, plan->var_count, env)) continue;
    plans.push_back(Term::structure(intern("$plan"), {Term::string(plan_to_string(*plan))}));
    labels.push_back(plan->label);
  }
  if (!call.unify_arg(1, Term::list(plans))) return IaResult::fail();
  if (call.arity() >= 3 && !call.unify_arg(2, Term::list(labels))) return IaResult::fail();
  return IaResult::success();
}

IaResult plan_label(IaCall& call) {
  if (call.arity() < 2) return IaResult::error(".plan_label needs 2 arguments", "wrong_arguments");
  const Term label = call.arg(1);
  for (const PlanPtr& plan : call.agent().plans().all()) {
    if (plan->label.functor() != label.functor()) continue;
    return call.unify_arg(0, Term::structure(intern("$plan"), {Term::string(plan_to_string(*plan))}))
               ? IaResult::success()
               : IaResult::fail();
  }
  return IaResult::fail();
}

IaResult list_plans(IaCall& call) {
  for (const PlanPtr& plan : call.agent().plans().all()) call.agent().print(plan_to_string(*plan));
  return IaResult::success();
}

}  // namespace

void register_plan_library(IaRegistry& registry) {
  registry.add(".add_plan", add_plan);
  registry.add(".remove_plan", remove_plan);
  registry.add(".relevant_plans", relevant_plans);
  registry.add(".plan_label", plan_label);
  registry.add(".list_plans", list_plans);
}

}  // namespace teamd
