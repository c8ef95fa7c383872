// Jason's `instanceof LogicalFormula` test for the formula argument of .findall, .setof,
// .count and .eval: literals, relational and logical expressions, and variables bound to
// them (strings, numbers and lists are not formulas).
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

bool is_formula_arg(const IaCall& call, std::size_t i);

}  // namespace teamd::stdlib
