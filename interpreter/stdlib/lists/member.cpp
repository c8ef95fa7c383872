// .member(X, List) (Jason's member.java): backtracks over the elements that unify with X
// (X is the pattern: its annotations must be a subset of the element's), in list order.
// The second argument must be a list (a list tail variable ends the enumeration).
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_member(IaRegistry& registry) {
  registry.add(".member", [](IaCall& call) {
    if (auto error = check_arity(call, "member", 2, 2)) return std::move(*error);
    const Term list = arg_value(call, 1);
    if (!list.is_list()) return wrong_argument("member", "second argument must be a list or a set");
    std::vector<Term> items = list_items(list);
    const ArgRef member = arg_ref(call, 0);
    std::size_t next = 0;
    return IaResult::solutions(generator([items = std::move(items), member, next](Bindings& env) mutable {
      while (next < items.size())
        if (unify_ref(env, member, items[next++])) return true;
      return false;
    }));
  });
}

}  // namespace teamd::stdlib
