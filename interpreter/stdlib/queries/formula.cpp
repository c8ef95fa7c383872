// The formula-argument test shared by the queries family (see formula.h).
#include "stdlib/queries/formula.h"

#include "logic/arith.h"

namespace teamd::stdlib {

bool is_formula_arg(const IaCall& call, std::size_t i) {
  const Term& t = *call.deref(i).term;
  if (t.is_var()) return true;  // Jason: an unbound VarTerm is a LogicalFormula (it fails later)
  if (t.is_literal()) return !t.is_nil();
  return t.is_expr() && !is_arithmetic_expr(t);
}

}  // namespace teamd::stdlib
