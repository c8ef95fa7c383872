// .range(Var, Start, End[, Step]) (Jason's range.java): with Var free, backtracks over
// Start, Start+Step, ... while not past End (all truncated to Java ints; Step defaults to
// 1, may be negative). With Var bound, true when Start =< Var =< End (Step ignored).
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {

void register_range(IaRegistry& registry) {
  registry.add(".range", [](IaCall& call) {
    if (auto error = check_arity(call, "range", 3, 4)) return std::move(*error);
    static constexpr const char* ordinal[] = {"first", "second", "third", "fourth"};
    int bounds[3] = {0, 0, 1};
    for (std::size_t i = 1; i < call.arity(); ++i) {
      const Term t = arg_value(call, i);
      if (!t.is_number())
        return wrong_argument("range", std::string(ordinal[i]) + " parameter ('" + to_string(t) +
                                           "') must be a number!");
      bounds[i - 1] = java_int(t.number_value());
    }
    const int start = bounds[0], end = bounds[1], step = bounds[2];
    const Term var = arg_value(call, 0);
    if (!var.is_var()) {
      if (!var.is_number()) return java_exception();  // a cast to NumberTerm in Jason
      const int value = java_int(var.number_value());
      return truth(value >= start && value <= end);
    }
    const ArgRef target = arg_ref(call, 0);
    long long value = static_cast<long long>(start) - step;
    return IaResult::solutions(generator([=](Bindings& env) mutable {
      const bool more = step > 0 ? value + step <= end : value + step >= end;
      if (!more) return false;
      value += step;
      unify_ref(env, target, Term::number(static_cast<double>(value)));
      return true;
    }));
  });
}

}  // namespace teamd::stdlib
