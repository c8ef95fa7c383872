// Plans as terms (terms/plan_term.h): what .relevant_plans, .plan_label and askHow answers
// give and what a braced plan in a program lowers to. Variables stay the plan's own.
#pragma once

#include <string_view>

#include "program/plan.h"
#include "terms/plan_term.h"

namespace teamd {

// "$trigger"('+!', g(X)) and so on.
Term trigger_to_term(const Trigger& trigger, PlanForm form = PlanForm::part);
// "$body"(F1, "$body"(F2, "$body")).
Term body_to_term(const Body& body, PlanForm form = PlanForm::part);
// "$plan"(Label, Trigger, Context, Body): `nolabel` for a plan without a label; its trigger
// and body in the part form (printed without braces).
Term plan_to_term(const Plan& plan, PlanForm form = PlanForm::term);
// The term with every variable unnamed (printed _N): plans as .relevant_plans, .plan_label
// and askHow give them (Jason gives fresh variables).
Term with_unnamed_vars(const Term& t);
// The prefix of a body formula ("!", "?", "-+" ...), empty for actions and constraints.
std::string_view step_prefix(StepKind kind);
// The kind of formula a prefix writes; action for any other text.
StepKind step_kind_of_prefix(std::string_view prefix);

}  // namespace teamd
