// .findall(Template, Query, List) (Jason's findall.java): List = Template under each
// solution of Query, in solution order (duplicates kept; [] when none).
#include "stdlib/queries/formula.h"
#include "stdlib/queries/queries.h"
#include "stdlib/queries/solution_collector.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_findall(IaRegistry& registry) {
  registry.add(".findall", [](IaCall& call) {
    if (auto error = check_arity(call, "findall", 3, 3)) return std::move(*error);
    if (!is_formula_arg(call, 1))
      return wrong_argument("findall", "second argument must be a formula");
    std::vector<Term> all;
    SolutionCollector collector(call);
    auto error = collector.for_each(
        call.raw_arg(1), [&](SolutionCollector& c) { all.push_back(c.take(call.raw_arg(0))); });
    if (error) return jason_exception(error->message);
    return truth(unify_arg(call, 2, Term::list(all)));
  });
}

}  // namespace teamd::stdlib
