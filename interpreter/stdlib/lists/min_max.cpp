// .min(List, Min) / .max(List, Max) (Jason's min.java, max.java): the first smallest /
// largest element in Jason's standard order (an empty list fails). The three-argument
// form .min(Var, Query, Min) takes the smallest value of Var over the solutions of Query
// (no solution: fails; Jason gets a Java null-pointer error there).
#include "stdlib/lists/lists.h"
#include "stdlib/queries/solution_collector.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/support/jason_order.h"

namespace teamd::stdlib {
namespace {

// `better(candidate, best)`: the candidate replaces the best so far.
template <typename Better>
IaResult extreme(IaCall& call, std::string_view name, Better better) {
  if (auto error = check_arity(call, name, 2, 3)) return std::move(*error);
  const Term first = arg_value(call, 0);
  if (!first.is_list() && call.arity() == 2)
    return wrong_argument(name, "first argument must be a list when two arguments are used");
  if (first.is_list()) {
    const std::vector<Term> items = list_items(first);
    if (items.empty()) return IaResult::fail();
    const Term* best = &items[0];
    for (const Term& t : items)
      if (better(t, *best)) best = &t;
    return truth(unify_arg(call, 1, *best));
  }
  SolutionCollector collector(call);
  std::optional<Term> best;
  auto error = collector.for_each(call.raw_arg(1), [&](SolutionCollector& c) {
    Term value = c.take(call.raw_arg(0));
    if (!best || better(value, *best)) best = std::move(value);
  });
  if (error) return jason_exception(error->message);
  if (!best) return IaResult::fail();
  return truth(unify_arg(call, 2, *best));
}

}  // namespace

void register_min_max(IaRegistry& registry) {
  registry.add(".min", [](IaCall& call) {
    return extreme(call, "min",
                   [](const Term& t, const Term& best) { return jason_compare(best, t) > 0; });
  });
  registry.add(".max", [](IaCall& call) {
    return extreme(call, "max",
                   [](const Term& t, const Term& best) { return jason_compare(best, t) < 0; });
  });
}

}  // namespace teamd::stdlib
