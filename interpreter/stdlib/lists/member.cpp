// .member(X, List) (Jason's member.java): backtracks over the elements that unify with X
// (X is the pattern: its annotations must be a subset of the element's), in list order.
// The second argument must be a list (a list tail variable ends the enumeration) or a set or
// queue of .set/.queue (in their order; a ground X is looked up).
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/collection.h"

namespace teamd::stdlib {

void register_member(IaRegistry& registry) {
  registry.add(".member", [](IaCall& call) {
    if (auto error = check_arity(call, "member", 2, 2)) return std::move(*error);
    const Term list = arg_value(call, 1);
    const ArgRef member = arg_ref(call, 0);
    if (list.is_object()) {  // a set, queue or map (its keys): a ground element is looked up
      const Collection& collection = collection_of(list);
      if (collection.kind() == CollectionKind::map) return IaResult::fail();  // Jason: no elements
      if (const Term x = arg_value(call, 0); x.is_ground()) return truth(collection.contains(x));
    }
    if (!list.is_list() && !list.is_object())
      return wrong_argument("member", "second argument must be a list or a set");
    std::vector<Term> items = list.is_object() ? collection_of(list).items() : list_items(list);
    std::size_t next = 0;
    return IaResult::solutions(
        generator([items = std::move(items), member, next](Bindings& env) mutable {
          while (next < items.size())
            if (unify_ref(env, member, items[next++])) return true;
          return false;
        }));
  });
}

}  // namespace teamd::stdlib
