// Annotated and negated variables (`X[a]`, `~X`, `~X[a]`, `_[code_line(L)]`): the
// structure "$avar"(X) carrying the variable's annotations and its strong negation.
#pragma once

#include "terms/term.h"

namespace teamd {

// The functor "$avar", interned at this fixed id by the atom table (terms/atom.cpp).
inline constexpr AtomId avar_functor = 16;

// Unifying X[a] with a literal binds X to the literal without its annotations (and
// without the ~ for ~X, which matches negated literals only), the annotations a subset
// as usual; resolving one whose X is bound gives the value with the annotations added
// and the negation applied (Jason's VarTerm).
inline bool is_annotated_var(const Term& t) noexcept {
  return t.is_structure() && t.functor() == avar_functor;
}
// A plain or annotated variable: what a variable trigger (`+!X`, `-!P[error(E)]`) holds;
// also NS::b and ns::X (a namespace or literal still a variable), which Jason's plan library
// keeps with the variable triggers.
inline bool is_var_literal(const Term& t) noexcept {
  return t.is_var() || is_annotated_var(t) ||
         (t.is_structure() && t.functor() == atoms::ns_functor && t.arity() == 2);
}

}  // namespace teamd
