// .add_plan(P[, Source[, begin|end]]), .remove_plan(Label[, Source]),
// .relevant_plans(Trigger, Plans[, Labels]), .relevant_plan(Trigger, Plan) (backtracking),
// .plan_label(Plan, Label), .list_plans.
#include <algorithm>

#include "agent/action_context.h"
#include "agent/plan_text.h"
#include "agent/relevant_plans.h"
#include "logic/unify.h"
#include "program/plan_as_term.h"
#include "stdlib/plans/plans.h"
#include "stdlib/support/ia_support.h"
#include "terms/plan_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term source_term(const Term& t) { return Term::structure(atoms::source, {t}); }

// Java's String.hashCode (UTF-16 code units; ASCII file names are one unit a byte).
std::uint32_t list_plans_string_hash(std::string_view s) {
  std::uint32_t h = 0;
  for (const unsigned char c : s) h = 31u * h + c;
  return h;
}

// Jason's PlanLibrary.getAsTxt(false): the plans grouped by their source file ("// plans
// from file:a.asl"), the groups in the order of a java.util.HashMap of the file names, the
// plans without a file (made by directives, added at run time) last; the kqml plans left out.
std::string plan_listing(const std::vector<PlanPtr>& plans) {
  std::vector<std::string> files;
  std::vector<std::string> texts;
  for (const PlanPtr& plan : plans) {
    if (atom_name(plan->label.functor()).starts_with("kqml")) continue;
    std::string file;
    for (const Term& a : list_items(plan->label.annots()))
      if (a.is_structure() && a.functor() == atoms::url && a.arity() == 1 && a.arg(0).is_string())
        file = std::string(a.arg(0).string_value());
    auto it = std::find(files.begin(), files.end(), file);
    if (it == files.end()) {
      files.push_back(file);
      texts.push_back(file.empty() ? "\n\n// plans without file\n\n"
                                   : "\n\n// plans from " + file + "\n\n");
      it = files.end() - 1;
    }
    texts[static_cast<std::size_t>(it - files.begin())] += plan_to_string(*plan) + "\n";
  }
  std::size_t capacity = 16;
  while (files.size() > capacity * 3 / 4) capacity *= 2;
  std::vector<std::size_t> order(files.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto bucket = [&](std::size_t i) {
    const std::uint32_t h = list_plans_string_hash(files[i]);
    return (h ^ (h >> 16)) & (capacity - 1);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return bucket(a) < bucket(b); });
  std::string out, end = "\n";
  for (const std::size_t i : order) (files[i].empty() ? end : out) += texts[i];
  return out + end;
}

IaResult add_plan(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".add_plan needs a plan", "wrong_arguments");
  ActionContext& agent = call.agent();
  const Term what = call.arg(0);
  const Term source = call.arity() >= 2 ? call.arg(1) : Term::atom(atoms::self);
  const bool at_beginning =
      call.arity() >= 3 && call.arg(2).is_atom() && atom_name(call.arg(2).atom_id()) == "begin";
  // .add_plan(P, Agent) stores plans as coming from another agent: only from trusted ones.
  if (source.is_atom() && source.atom_id() != atoms::self &&
      source.atom_id() != agent.name_atom() &&
      !agent.settings().trusts_plans_from(atom_name(source.atom_id()))) {
    agent.print("refused plans from " + std::string(atom_name(source.atom_id())) +
                " (.add_plan): not a trusted plan source");
    return IaResult::fail(
        Failure{intern("plan_refused"),
                "plans from " + std::string(atom_name(source.atom_id())) + " are not trusted",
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

// A plan as a plan term, printed as Jason prints one: { @label +!g(_5) : c <- b } (fresh
// unnamed variables, as Jason's copies of plans have).
Term plan_as_term(const Plan& plan) { return with_unnamed_vars(plan_to_term(plan)); }

// The plans whose trigger unifies with `trigger`, in library order.
std::vector<PlanPtr> relevant_to(ActionContext& agent, const Trigger& trigger) {
  return relevant_plans_of(agent.plans(), trigger);
}

IaResult remove_plan(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".remove_plan needs a label", "wrong_arguments");
  const Term what = call.arg(0);
  const Term source = call.arity() >= 2 ? call.arg(1) : Term::atom(atoms::self);
  std::vector<Term> items = what.is_list() ? list_items(what) : std::vector<Term>{what};
  for (const Term& item : items)
    call.agent().plans().remove(label_from_term(item), source_term(source));
  return IaResult::success();
}

IaResult relevant_plans(IaCall& call) {
  if (call.arity() < 2)
    return IaResult::error(".relevant_plans needs 2 arguments", "wrong_arguments");
  auto trigger = trigger_from_term(call.arg(0));
  if (!trigger) return IaResult::error(trigger.error().message, "wrong_arguments");
  std::vector<Term> plans;
  std::vector<Term> labels;
  for (const PlanPtr& plan : relevant_to(call.agent(), *trigger)) {
    plans.push_back(plan_as_term(*plan));
    labels.push_back(plan->label);
  }
  if (!call.unify_arg(1, Term::list(plans))) return IaResult::fail();
  if (call.arity() >= 3 && !call.unify_arg(2, Term::list(labels))) return IaResult::fail();
  return IaResult::success();
}

// .plan_label(P, L) as Jason: L given, P is that plan; P a plan term, L its label; both
// free, backtracking over every plan with its label.
IaResult plan_label(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "plan_label", 2, 2)) return std::move(*error);
  const Term plan_arg = call.arg(0);
  const Term label = call.arg(1);
  if (!plan_arg.is_var() && label.is_var()) {
    // A plan term's label as written, even a variable ({ @_ +!g <- b }).
    if (is_plan_term(plan_arg)) return stdlib::truth(call.unify_arg(1, plan_arg.arg(0)));
    auto plan = plan_from_term(plan_arg);
    if (!plan) return IaResult::fail();
    return stdlib::truth(call.unify_arg(1, (*plan)->label));
  }
  if (!label.is_var()) {
    for (const PlanPtr& plan : call.agent().plans().all()) {
      if (plan->label.functor() != label.functor()) continue;
      return stdlib::truth(call.unify_arg(0, plan_as_term(*plan)));
    }
    return IaResult::fail();
  }
  std::vector<PlanPtr> plans = call.agent().plans().all();
  const stdlib::ArgRef plan_ref = stdlib::arg_ref(call, 0), label_ref = stdlib::arg_ref(call, 1);
  std::size_t next = 0;
  return IaResult::solutions(stdlib::generator(
      [plans = std::move(plans), plan_ref, label_ref, next](Bindings& env) mutable {
        while (next < plans.size()) {
          const Plan& plan = *plans[next++];
          const Bindings::Mark mark = env.mark();
          if (stdlib::unify_ref(env, label_ref, plan.label) &&
              stdlib::unify_ref(env, plan_ref, plan_as_term(plan)))
            return true;
          env.undo(mark);
        }
        return false;
      }));
}

// .relevant_plan(Trigger, P): backtracks over the relevant plans (Jason's relevant_plan.java);
// with Trigger free and P a plan term, Trigger is P's trigger.
IaResult relevant_plan(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "relevant_plan", 2, 2)) return std::move(*error);
  const Term trigger_arg = call.arg(0);
  if (trigger_arg.is_var() && !call.arg(1).is_var()) {
    auto plan = plan_from_term(call.arg(1));
    if (!plan) return IaResult::fail();
    return stdlib::truth(call.unify_arg(0, trigger_to_term((*plan)->trigger)));
  }
  auto trigger = trigger_from_term(trigger_arg);
  if (!trigger)
    return stdlib::wrong_argument("relevant_plan", "first argument '" + to_string(trigger_arg) +
                                                       "' must follow the syntax of a trigger.");
  std::vector<PlanPtr> plans = relevant_to(call.agent(), *trigger);
  const stdlib::ArgRef plan_ref = stdlib::arg_ref(call, 1);
  std::size_t next = 0;
  return IaResult::solutions(
      stdlib::generator([plans = std::move(plans), plan_ref, next](Bindings& env) mutable {
        while (next < plans.size())
          if (stdlib::unify_ref(env, plan_ref, plan_as_term(*plans[next++]))) return true;
        return false;
      }));
}

// .list_plans prints every plan; .list_plans({+!g(_)}) the plans relevant for that trigger.
IaResult list_plans(IaCall& call) {
  if (call.arity() == 0) {
    call.agent().print(plan_listing(call.agent().plans().all()));
    return IaResult::success();
  }
  auto trigger = trigger_from_term(call.arg(0));
  if (!trigger) return IaResult::error(trigger.error().message, "wrong_arguments");
  for (const PlanPtr& plan : relevant_to(call.agent(), *trigger))
    call.agent().print(plan_to_string(*plan));
  return IaResult::success();
}

}  // namespace

void register_plan_library(IaRegistry& registry) {
  registry.add(".add_plan", add_plan);
  registry.add(".remove_plan", remove_plan);
  registry.add(".relevant_plans", relevant_plans);
  registry.add(".plan_label", plan_label);
  registry.add(".relevant_plan", relevant_plan);
  registry.add(".list_plans", list_plans);
}

}  // namespace teamd
