// Plans as data: from the terms agents pass around (strings, `{ ... }` plan terms) to
// plans, and plans back to Jason's text (for askHow, .relevant_plans, listings).
#pragma once

#include <string>

#include "program/plan.h"
#include "util/expected.h"

namespace teamd {

// A plan from a string or a "$plan"(Text) term (what `{ @l +!g <- b }` lowers to).
Expected<PlanPtr> plan_from_term(const Term& term);
// A plan's label as .remove_plan and untellHow take it: a label term, a string "@lbl"
// (or "lbl"), or a plan (its label).
Term label_from_term(const Term& term);
// A trigger from a plan term `{+!g(_)}`, a string "+!g(_)", or a plan.
Expected<Trigger> trigger_from_term(const Term& term);
// Jason's text of a plan: "@label +!g(X) : ctx <- a; b."
std::string plan_to_string(const Plan& plan);
std::string body_to_string(const Body& body);

}  // namespace teamd
