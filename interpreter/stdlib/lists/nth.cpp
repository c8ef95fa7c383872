// .nth(Index, ListOrString, Element) (Jason's nth.java): with a number, the element at that
// 0-based index (out of range: error "nth: index I is out of bounds (N)"); with a free
// index, backtracks over the elements unifying with Element, binding their index.
// Strings are seen as the list of their bytes, each a one-character string.
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {

void register_nth(IaRegistry& registry) {
  registry.add(".nth", [](IaCall& call) {
    if (auto error = check_arity(call, "nth", 3, 3)) return std::move(*error);
    const Term index = arg_value(call, 0);
    const Term source = arg_value(call, 1);
    if (!is_numeric(index) && !index.is_var())
      return wrong_argument("nth", "the first argument should be numeric or a variable -- not '" +
                                       to_string(index) + "'.");
    if (!source.is_list() && !source.is_string())
      return wrong_argument("nth", "the second argument should be a list or string and not '" +
                                       to_string(source) + "'.");
    std::vector<Term> items;
    if (source.is_list()) {
      items = list_items(source);
    } else {
      for (char byte : source.string_value()) items.push_back(Term::string(std::string(1, byte)));
    }
    if (index.is_number()) {
      const int i = java_int(index.number_value());
      if (i < 0 || static_cast<std::size_t>(i) >= items.size())
        return jason_exception("nth: index " + std::to_string(i) + " is out of bounds (" +
                               std::to_string(items.size()) + ")");
      return truth(unify_arg(call, 2, items[static_cast<std::size_t>(i)]));
    }
    if (!index.is_var()) return IaResult::fail();  // an expression not yet evaluable
    const ArgRef element = arg_ref(call, 2);
    const ArgRef position = arg_ref(call, 0);
    std::size_t next = 0;
    return IaResult::solutions(
        generator([items = std::move(items), element, position, next](Bindings& env) mutable {
          while (next < items.size()) {
            const std::size_t i = next++;
            if (unify_ref(env, element, items[i])) {
              unify_ref(env, position, Term::number(static_cast<double>(i)));
              return true;
            }
          }
          return false;
        }));
  });
}

}  // namespace teamd::stdlib
