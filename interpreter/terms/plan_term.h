// Plans, triggers and plan bodies as terms (Jason's Plan, Trigger and PlanBody used as
// terms): structures that unify by structure, print as Jason prints them, and turn back
// into plans (agent/plan_text.h).
//   {@l +!g(X) : c <- a; !b}  "$plan"(l, "$trigger"('+!', g(X)), c, "$body"(a, "$body"("$step"('!',
//   b), "$body")))
//   {+!g(X)}                  "$trigger"('+!', g(X))
//   { a; b }                  "$body"(a, "$body"(b, "$body"));  { } is the atom "$body"
// A plan without a label has the label `nolabel`, without a context `true` (Jason's
// Plan.getTerm). A body is a chain: {H; R} unifies H with the first formula and R with the
// rest, the empty body `{ }` after the last. A formula with a prefix (!g, ?g, +b, -+b) is
// "$step"(Prefix, Term); actions, internal actions and constraints are themselves; if,
// while and for are .if_then_else(C, Then[, Else]), .loop(C, Body), .foreach(C, Body) as in
// Jason; forks .fork(and|or, Branch, ...).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "terms/term.h"

namespace teamd {

// Jason prints a plan, trigger or body written in braces ({+!g}, { a; b }) with its braces,
// and one taken from a plan (by =.., or a plan the interpreter hands over) without them:
// the second kind has the functor with a final '_' ("$plan_", "$trigger_", "$body_").
// Both kinds unify and compare equal (plan_functors_alias).
enum class PlanForm : std::uint8_t { term, part };

inline AtomId plan_term_functor(PlanForm form = PlanForm::term) {
  static const AtomId ids[] = {intern("$plan"), intern("$plan_")};
  return ids[static_cast<int>(form)];
}
inline AtomId trigger_term_functor(PlanForm form = PlanForm::term) {
  static const AtomId ids[] = {intern("$trigger"), intern("$trigger_")};
  return ids[static_cast<int>(form)];
}
inline AtomId body_term_functor(PlanForm form = PlanForm::term) {
  static const AtomId ids[] = {intern("$body"), intern("$body_")};
  return ids[static_cast<int>(form)];
}
inline AtomId step_term_functor() {
  static const AtomId id = intern("$step");
  return id;
}
inline AtomId nolabel_atom() {
  static const AtomId id = intern("nolabel");
  return id;
}

inline bool is_plan_functor(AtomId f) noexcept {
  return f == plan_term_functor(PlanForm::term) || f == plan_term_functor(PlanForm::part);
}
inline bool is_trigger_functor(AtomId f) noexcept {
  return f == trigger_term_functor(PlanForm::term) || f == trigger_term_functor(PlanForm::part);
}
inline bool is_body_functor(AtomId f) noexcept {
  return f == body_term_functor(PlanForm::term) || f == body_term_functor(PlanForm::part);
}
// Two different functors that name the same kind of plan term (only asked when they differ).
inline bool plan_functors_alias(AtomId a, AtomId b) noexcept {
  return (is_body_functor(a) && is_body_functor(b)) ||
         (is_trigger_functor(a) && is_trigger_functor(b)) ||
         (is_plan_functor(a) && is_plan_functor(b));
}

inline bool is_plan_term(const Term& t) noexcept {
  return t.is_structure() && t.arity() == 4 && is_plan_functor(t.functor()) && !t.negated();
}
inline bool is_trigger_term(const Term& t) noexcept {
  return t.is_structure() && t.arity() == 2 && is_trigger_functor(t.functor()) && !t.negated();
}
inline bool is_step_term(const Term& t) noexcept {
  return t.is_structure() && t.arity() == 2 && t.functor() == step_term_functor() && !t.negated();
}
inline bool is_empty_body_term(const Term& t) noexcept {
  return t.is_atom() && is_body_functor(t.atom_id());
}
inline bool is_body_term(const Term& t) noexcept {
  return is_empty_body_term(t) ||
         (t.is_structure() && t.arity() == 2 && is_body_functor(t.functor()) && !t.negated());
}
inline PlanForm form_of(const Term& t) noexcept {
  const AtomId f = t.functor();
  return f == plan_term_functor(PlanForm::part) || f == trigger_term_functor(PlanForm::part) ||
                 f == body_term_functor(PlanForm::part)
             ? PlanForm::part
             : PlanForm::term;
}

// The end of a body: `{ }` written alone is the term form, the end of a chain the part form
// (Jason prints the rest R of {a} = {H; R} as nothing).
inline Term empty_body_term(PlanForm form = PlanForm::part) {
  return Term::atom(body_term_functor(form));
}
// The body of `formulas` in order, ending in `rest` (the empty body unless given).
Term body_term(std::span<const Term> formulas, Term rest = empty_body_term(),
               PlanForm form = PlanForm::part);
// The formulas of a body term (stops at a rest that is not a body, returned through `rest`).
std::vector<Term> body_formulas(const Term& body, Term* rest = nullptr);

}  // namespace teamd
