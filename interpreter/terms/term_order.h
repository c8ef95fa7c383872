// Jason's standard order of terms (used by .sort, annotation order, relational
// operators on non-numbers) and structural equality (the `==` operator).
#pragma once

#include <cstddef>

#include "terms/term.h"

namespace teamd {

// Negative, zero or positive as `a` sorts before, with or after `b`:
// variables < numbers < strings < atoms and structures (by arity, functor, args) .
int compare_terms(const Term& a, const Term& b);

// Structural equality; numbers by value, literals including annotations (as sets).
bool equal_terms(const Term& a, const Term& b);

// A hash consistent with equal_terms, ignoring annotations.
std::size_t hash_term(const Term& t);

}  // namespace teamd
