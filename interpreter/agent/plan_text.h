// Plans as data: from the terms agents pass around (strings, `{ ... }` plan terms) to
// plans, and plans back to Jason's text (for listings and error reports).
#pragma once

#include <string>

#include "agent/intention.h"
#include "program/plan.h"
#include "util/expected.h"

namespace teamd {

// A plan from a string, a plan term or a trigger term (terms/plan_term.h: what
// `{ @l +!g <- b }` and `{+!g}` lower to), which must be resolved (standalone).
Expected<PlanPtr> plan_from_term(const Term& term);
// A plan's label as .remove_plan and untellHow take it: a label term, a string "@lbl"
// (or "lbl"), or a plan (its label).
Term label_from_term(const Term& term);
// A trigger from a plan term `{+!g(_)}`, a string "+!g(_)", or a plan.
Expected<Trigger> trigger_from_term(const Term& term);
// Jason's text of a plan: "@label +!g(X) : ctx <- a; b."
std::string plan_to_string(const Plan& plan);
std::string body_to_string(const Body& body);
// Jason's code_src of a position in `plan`'s file: the source as the agent's url names it
// ("file:a.asl", relative to the project), from the label's url(...) when it names the same
// file, else "file:" + the path.
std::string jason_source_url(const Plan& plan, AtomId file);
// Jason's SourceInfo text of a position: "file:a.asl:8".
std::string jason_position(const Plan& plan, const SourcePos& pos);
// Jason's text of an intended means, as its warnings print intentions:
// "+!g[source(self)] <- ... rest; of; body / {X=1, Y=a}" (the unifier: the plan's bound
// variables in plan order; Jason's is a hash map's).
std::string jason_means_text(const IntendedMeans& means);
// Jason's Unifier text "{X=1, Y=a}" of the means' bound plan variables.
std::string jason_unifier_text(const IntendedMeans& means);

}  // namespace teamd
