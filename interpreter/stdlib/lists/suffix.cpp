// .suffix(Suffix, ListOrString) (Jason's suffix.java): backtracks over the suffixes,
// longest first, ending with [] (or ""); a list ending in a tail variable yields no [].
// Suffix is the pattern of each unification.
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_suffix(IaRegistry& registry) {
  registry.add(".suffix", [](IaCall& call) {
    if (auto error = check_arity(call, "suffix", 2, 2)) return std::move(*error);
    const Term suffix = arg_value(call, 0);
    const Term whole = arg_value(call, 1);
    if (!suffix.is_list() && !suffix.is_var() && !suffix.is_string())
      return wrong_argument("suffix", "first argument must be a list, string, or a variable");
    if (!whole.is_list() && !whole.is_string())
      return wrong_argument("suffix", "second argument must be either a list or a string");
    const ArgRef pattern = arg_ref(call, 0);
    const bool is_list = whole.is_list();
    Term tail;
    std::vector<Term> items = is_list ? list_items(whole, &tail) : std::vector<Term>{};
    std::u16string text = is_list ? std::u16string() : to_java(whole.string_value());
    // Candidates start at 0 .. size; the empty one only when the list is proper (or a string).
    const std::size_t size = is_list ? items.size() : text.size();
    const std::size_t last = (is_list && !tail.is_nil()) ? size : size + 1;
    std::size_t start = 0;
    return IaResult::solutions(generator([=](Bindings& env) mutable {
      while (start < last) {
        const std::size_t s = start++;
        const Term candidate =
            is_list ? Term::list(std::vector<Term>(items.begin() + static_cast<std::ptrdiff_t>(s),
                                                   items.end()))
                    : Term::string(from_java(text.substr(s)));
        if (unify_ref(env, pattern, candidate)) return true;
      }
      return false;
    }));
  });
}

}  // namespace teamd::stdlib
