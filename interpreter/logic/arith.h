// Arithmetic with Jason's results: numbers are doubles, `/` divides exactly (5/2 = 2.5),
// `div` as Java's (int) x / (int) y, `mod` as Java's double % (-7 mod 3 = -1, 7.5 mod 2 = 1.5),
// and the math.* functions.
#pragma once

#include <cstdint>

#include "logic/bindings.h"
#include "util/expected.h"

namespace teamd {

// What functions that look at the agent need (.count) and the agent's random source.
class ArithContext {
 public:
  virtual ~ArithContext() = default;
  // The number of solutions of a resolved (standalone) query, for .count(Query).
  virtual Expected<double> count_solutions(const Term& query) = 0;
  virtual double random_unit() = 0;  // uniform in [0, 1)
  // A function the agent's program defines ({ register_function(...) }), with its
  // arguments resolved; an error when there is none of that name and arity.
  virtual Expected<double> user_function(AtomId name, const std::vector<Term>& args) {
    (void)args;
    return Error{"unknown arithmetic function " + std::string(atom_name(name))};
  }
};

// The context functions use when evaluate() gets none (resolve() evaluating `.count(b(_))`
// or `math.random` in a plan body): the agent running on this thread, which Agent::run sets
// with this scope for its turn.
class ArithContextScope {
 public:
  explicit ArithContextScope(ArithContext* context);
  ~ArithContextScope();
  ArithContextScope(const ArithContextScope&) = delete;
  ArithContextScope& operator=(const ArithContextScope&) = delete;

 private:
  ArithContext* previous_;
};

// Evaluates the arithmetic term `t` (a number, a bound variable or an expression).
// Errors: unbound variable, non-number operand, unknown function, division by zero in div (x mod 0
// is NaN, as in Java).
Expected<double> evaluate(const Term& t, std::uint32_t offset, const Bindings& env,
                          ArithContext* context = nullptr);

// True when `t` is an arithmetic expression (so resolve() evaluates it when ground).
inline bool is_arithmetic_expr(const Term& t) { return t.is_expr() && is_arithmetic(t.op()); }

}  // namespace teamd
