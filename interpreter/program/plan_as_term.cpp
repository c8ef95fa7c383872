// Plans, triggers and bodies as terms.
#include "program/plan_as_term.h"

#include "terms/plan_term.h"

namespace teamd {
namespace {

Term formula_term(const Step& step);

Term control_term(std::string_view name, std::vector<Term> args) {
  return Term::structure(intern(name), std::move(args));
}

// if (c1) {b1} elif (c2) {b2} else {e}: .if_then_else(c1, b1, { .if_then_else(c2, b2, e) }).
Term if_term(const Step& step, std::size_t branch) {
  const Branch& b = step.branches[branch];
  std::vector<Term> args{b.condition, body_to_term(*b.body)};
  if (branch + 1 < step.branches.size()) {
    const Term rest = if_term(step, branch + 1);
    args.push_back(body_term(std::span<const Term>(&rest, 1)));
  } else if (step.else_body) {
    args.push_back(body_to_term(*step.else_body));
  }
  return control_term(".if_then_else", std::move(args));
}

Term formula_term(const Step& step) {
  switch (step.kind) {
    case StepKind::action:
    case StepKind::internal_action:
    case StepKind::constraint:
      return step.term;
    case StepKind::if_:
      return if_term(step, 0);
    case StepKind::while_:
      return control_term(".loop",
                          {step.branches[0].condition, body_to_term(*step.branches[0].body)});
    case StepKind::for_:
      return control_term(".foreach",
                          {step.branches[0].condition, body_to_term(*step.branches[0].body)});
    case StepKind::fork_and:
    case StepKind::fork_or: {
      std::vector<Term> args{Term::atom(step.kind == StepKind::fork_and ? "and" : "or")};
      for (const Branch& b : step.branches) args.push_back(body_to_term(*b.body));
      return control_term(".fork", std::move(args));
    }
    default:
      return Term::structure(step_term_functor(), {Term::atom(step_prefix(step.kind)), step.term});
  }
}

}  // namespace

Term with_unnamed_vars(const Term& t) {
  switch (t.kind()) {
    case TermKind::var:
      return Term::var(t.var_index(), atoms::anonymous);
    case TermKind::structure: {
      if (t.is_ground()) return t;
      std::vector<Term> args;
      args.reserve(t.arity());
      for (const Term& a : t.args()) args.push_back(with_unnamed_vars(a));
      return Term::structure(t.functor(), std::move(args), with_unnamed_vars(t.annots()),
                             t.negated());
    }
    case TermKind::cons:
      if (t.is_ground()) return t;
      return Term::cons(with_unnamed_vars(t.head()), with_unnamed_vars(t.tail()));
    case TermKind::expr: {
      if (t.is_ground()) return t;
      std::vector<Term> operands;
      for (const Term& o : t.operands()) operands.push_back(with_unnamed_vars(o));
      return Term::expr(t.op(), std::move(operands), t.function());
    }
    default:
      return t;
  }
}

std::string_view step_prefix(StepKind kind) {
  switch (kind) {
    case StepKind::achieve:
      return "!";
    case StepKind::achieve_new_focus:
      return "!!";
    case StepKind::test:
      return "?";
    case StepKind::add_belief:
      return "+";
    case StepKind::add_belief_new_focus:
      return "++";
    case StepKind::add_belief_front:
      return "+<";
    case StepKind::add_belief_end:
      return "+>";
    case StepKind::remove_belief:
      return "-";
    case StepKind::remove_belief_new_focus:
      return "--";
    case StepKind::replace_belief:
      return "-+";
    default:
      return "";
  }
}

StepKind step_kind_of_prefix(std::string_view prefix) {
  static constexpr StepKind kinds[] = {
      StepKind::achieve,        StepKind::achieve_new_focus,    StepKind::test,
      StepKind::add_belief,     StepKind::add_belief_new_focus, StepKind::add_belief_front,
      StepKind::add_belief_end, StepKind::remove_belief,        StepKind::remove_belief_new_focus,
      StepKind::replace_belief};
  for (const StepKind kind : kinds)
    if (step_prefix(kind) == prefix) return kind;
  return StepKind::action;
}

Term trigger_to_term(const Trigger& trigger, PlanForm form) {
  std::string kind(trigger.op == TriggerOp::add      ? "+"
                   : trigger.op == TriggerOp::remove ? "-"
                                                     : "^");
  if (trigger.type == TriggerType::achieve) kind += '!';
  if (trigger.type == TriggerType::test) kind += '?';
  return Term::structure(trigger_term_functor(form), {Term::atom(kind), trigger.literal});
}

Term body_to_term(const Body& body, PlanForm form) {
  std::vector<Term> formulas;
  formulas.reserve(body.size());
  for (const Step& step : body) formulas.push_back(formula_term(step));
  // A variable as the last formula is the rest of the body (Jason): {H; R} and {@L +!T <- B}
  // unify R and B with the rest, however long.
  Term rest = empty_body_term();
  if (!body.empty() && body.back().kind == StepKind::action && body.back().term.is_var()) {
    rest = formulas.back();
    formulas.pop_back();
  }
  return body_term(formulas, std::move(rest), form);
}

Term plan_to_term(const Plan& plan, PlanForm form) {
  Term label = plan.label.is_nil() ? Term::atom(nolabel_atom()) : plan.label;
  return Term::structure(plan_term_functor(form),
                         {std::move(label), trigger_to_term(plan.trigger), plan.context,
                          plan.body ? body_to_term(*plan.body) : empty_body_term()});
}

}  // namespace teamd
