// The beliefs family: .abolish .asserta .assertz .belief (belief base access and change,
// with Jason's external +b/-b events) and .add_annot .remove_source_annot
// .add_nested_source (annotation rewriting), .perceive.
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

void register_abolish(IaRegistry& registry);
void register_assert(IaRegistry& registry);  // .asserta .assertz
void register_belief(IaRegistry& registry);
void register_add_annot(IaRegistry& registry);
void register_remove_source_annot(IaRegistry& registry);
void register_add_nested_source(IaRegistry& registry);
void register_perceive(IaRegistry& registry);
void register_rules(IaRegistry& registry);  // .relevant_rules .list_rules (rules.cpp)

// Jason's Literal.addAnnots / delSources on terms, shared with the agent runtime's
// message handling (add_nested_source is what received tell/achieve contents get).
Term add_nested_source(const Term& term, const Term& source);
Term remove_sources(const Term& literal);

}  // namespace teamd::stdlib
