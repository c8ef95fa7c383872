// Rules as terms (`{a :- b & c}`, Jason's Rule): the structure ":-"(Head, Body), what a
// rule term in a plan lowers to and what `+R` with such an R adds to the belief base as a rule.
#pragma once

#include "terms/term.h"

namespace teamd {

// The functor ":-", interned at this fixed id by the atom table (terms/atom.cpp).
inline constexpr AtomId rule_functor = 17;

inline bool is_rule_term(const Term& t) noexcept {
  return t.is_structure() && t.functor() == rule_functor && t.arity() == 2 && !t.negated();
}

}  // namespace teamd
