// .shuffle(List, Shuffled) (Jason's shuffle.java): the elements in a random order (Jason
// uses an unseeded generator, so the order is never reproducible; teamd draws from the
// agent's generator).
#include <cmath>

#include "agent/agent.h"
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_shuffle(IaRegistry& registry) {
  registry.add(".shuffle", [](IaCall& call) {
    if (auto error = check_arity(call, "shuffle", 2, 2)) return std::move(*error);
    const Term list = arg_value(call, 0);
    if (!list.is_list()) return wrong_argument("shuffle", "first argument must be a list");
    std::vector<Term> items = list_items(list);
    for (std::size_t i = items.size(); i > 1; --i) {
      auto j = static_cast<std::size_t>(std::floor(call.agent().random_unit() * static_cast<double>(i)));
      if (j >= i) j = i - 1;
      std::swap(items[i - 1], items[j]);
    }
    return truth(unify_arg(call, 1, Term::list(items)));
  });
}

}  // namespace teamd::stdlib
