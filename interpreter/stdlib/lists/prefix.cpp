// .prefix(Prefix, ListOrString) (Jason's prefix.java): backtracks over the prefixes,
// longest first, ending with [] (or ""). Prefix is the pattern of each unification.
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_prefix(IaRegistry& registry) {
  registry.add(".prefix", [](IaCall& call) {
    if (auto error = check_arity(call, "prefix", 2, 2)) return std::move(*error);
    const Term prefix = arg_value(call, 0);
    const Term whole = arg_value(call, 1);
    if (!prefix.is_list() && !prefix.is_var() && !prefix.is_string())
      return wrong_argument("prefix", "first argument must be a list, string, or a variable");
    if (!whole.is_list() && !whole.is_string())
      return wrong_argument("prefix", "second argument must be either a list or a string");
    const ArgRef pattern = arg_ref(call, 0);
    const bool is_list = whole.is_list();
    std::vector<Term> items = is_list ? list_items(whole) : std::vector<Term>{};
    std::u16string text = is_list ? std::u16string() : to_java(whole.string_value());
    std::size_t length = is_list ? items.size() : text.size();
    bool tried_empty = false;
    return IaResult::solutions(generator([=](Bindings& env) mutable {
      while (length > 0) {
        const std::size_t n = length--;
        const Term candidate =
            is_list ? Term::list(std::vector<Term>(items.begin(),
                                                   items.begin() + static_cast<std::ptrdiff_t>(n)))
                    : Term::string(from_java(text.substr(0, n)));
        if (unify_ref(env, pattern, candidate)) return true;
      }
      if (!tried_empty) {
        tried_empty = true;
        if (unify_ref(env, pattern, is_list ? Term::nil() : Term::string(""))) return true;
      }
      return false;
    }));
  });
}

}  // namespace teamd::stdlib
