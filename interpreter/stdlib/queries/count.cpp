// .count(Query, N) (Jason's count.java): N = the number of solutions of Query.
#include "stdlib/queries/formula.h"
#include "stdlib/queries/queries.h"
#include "stdlib/queries/solution_collector.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_count(IaRegistry& registry) {
  registry.add(".count", [](IaCall& call) {
    if (auto error = check_arity(call, "count", 2, 2)) return std::move(*error);
    if (!is_formula_arg(call, 0))
      return wrong_argument("count", "first argument must be a formula");
    double n = 0;
    SolutionCollector collector(call);
    auto error = collector.for_each(call.raw_arg(0), [&](SolutionCollector&) { ++n; });
    if (error) return jason_exception(error->message);
    return truth(unify_arg(call, 1, Term::number(n)));
  });
}

}  // namespace teamd::stdlib
