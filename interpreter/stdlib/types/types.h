// The types family: .ground .atom .number .structure .literal .list .type .copy_term
// .rename_apart .internal_action.
// Jason's class tests on terms, mapped onto teamd's term kinds by jason_types().
#pragma once

#include <vector>

#include "agent/internal_action.h"

namespace teamd::stdlib {

// Jason's type names of a term, in .type's order: number, atom, literal, string, list,
// structure, ground, free. Atoms (arity 0, no annotations, not negated) are Jason's Atom
// class, which is not a structure; lists, including [], are structures but not literals.
std::vector<AtomId> jason_types(const Term& t);

void register_type_tests(IaRegistry& registry);  // .ground .atom .number .structure .literal .list
void register_type(IaRegistry& registry);
void register_copy_term(IaRegistry& registry);  // .copy_term .rename_apart
void register_internal_action(IaRegistry& registry);

}  // namespace teamd::stdlib
