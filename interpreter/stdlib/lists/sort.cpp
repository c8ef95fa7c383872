// .sort(List, Sorted) (Jason's sort.java): a stable sort in Jason's standard order
// (numbers < strings < lists < atoms and structures < variables), duplicates kept.
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/support/jason_order.h"

namespace teamd::stdlib {

void register_sort(IaRegistry& registry) {
  registry.add(".sort", [](IaCall& call) {
    if (auto error = check_arity(call, "sort", 2, 2)) return std::move(*error);
    const Term list = arg_value(call, 0);
    if (!list.is_list()) return wrong_argument("sort", "first argument must be a list");
    std::vector<Term> items = list_items(list);
    jason_sort(items);
    return truth(unify_value(call, Term::list(items), 1));
  });
}

}  // namespace teamd::stdlib
