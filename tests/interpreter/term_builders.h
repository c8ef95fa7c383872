// Short builders for hand-written terms in tests: a("x"), num(2.5), v(0, "X"), s("f", {...}),
// op(Op::add, x, y). One definition for every test file that builds terms by hand.
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "terms/term.h"

namespace teamd::testing {

inline Term a(std::string_view n) { return Term::atom(n); }
inline Term num(double d) { return Term::number(d); }
inline Term v(std::uint32_t i, std::string_view n) { return Term::var(i, intern(n)); }
inline Term s(std::string_view f, std::vector<Term> args, Term annots = Term()) {
  return Term::structure(intern(f), std::move(args), std::move(annots));
}
inline Term op(Op o, Term x, Term y) { return Term::expr(o, {std::move(x), std::move(y)}); }

}  // namespace teamd::testing
