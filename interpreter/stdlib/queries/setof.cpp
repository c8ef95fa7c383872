// .setof(Template, Query, Set) (Jason's setof.java): as .findall, but sorted in Jason's
// standard order without duplicates (a TreeSet).
#include "stdlib/queries/formula.h"
#include "stdlib/queries/queries.h"
#include "stdlib/queries/solution_collector.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/support/jason_order.h"

namespace teamd::stdlib {

void register_setof(IaRegistry& registry) {
  registry.add(".setof", [](IaCall& call) {
    if (auto error = check_arity(call, "setof", 3, 3)) return std::move(*error);
    if (!is_formula_arg(call, 1))
      return wrong_argument("setof", "second argument must be a formula");
    std::vector<Term> all;
    SolutionCollector collector(call);
    auto error = collector.for_each(
        call.raw_arg(1), [&](SolutionCollector& c) { all.push_back(c.take(call.raw_arg(0))); });
    if (error) return jason_exception(error->message);
    return truth(unify_arg(call, 2, Term::list(jason_set(all))));
  });
}

}  // namespace teamd::stdlib
