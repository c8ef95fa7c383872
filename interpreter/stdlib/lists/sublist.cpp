// .sublist(Sub, List) (Jason's sublist.java): backtracks over the contiguous sublists of
// List: for each start position, longest first ([a,b,c], [a,b], [a], [b,c], [b], [c]),
// and finally []. Sub is the pattern of each unification.
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_sublist(IaRegistry& registry) {
  registry.add(".sublist", [](IaCall& call) {
    if (auto error = check_arity(call, "sublist", 2, 2)) return std::move(*error);
    const Term sub = arg_value(call, 0);
    const Term list = arg_value(call, 1);
    if (!sub.is_list() && !sub.is_var())
      return wrong_argument("sublist", "first argument must be a list or a variable");
    if (!list.is_list()) return wrong_argument("sublist", "second argument must be a list");
    std::vector<Term> items = list_items(list);
    const ArgRef pattern = arg_ref(call, 0);
    std::size_t start = 0, length = items.size();
    bool tried_empty = false;
    return IaResult::solutions(generator([items = std::move(items), pattern, start, length,
                                          tried_empty](Bindings& env) mutable {
      while (start < items.size()) {
        while (length > 0) {
          const auto first = items.begin() + static_cast<std::ptrdiff_t>(start);
          const Term candidate =
              Term::list(std::vector<Term>(first, first + static_cast<std::ptrdiff_t>(length--)));
          if (unify_ref(env, pattern, candidate)) return true;
        }
        ++start;
        length = items.size() - start;
      }
      if (!tried_empty) {
        tried_empty = true;
        if (unify_ref(env, pattern, Term::nil())) return true;
      }
      return false;
    }));
  });
}

}  // namespace teamd::stdlib
