// .reverse(ListOrString, Result) (Jason's reverse.java): the list reversed (a tail
// variable stays the tail: [a,b|T] gives [b,a|T]) or the string reversed.
#include <algorithm>

#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {

void register_reverse(IaRegistry& registry) {
  registry.add(".reverse", [](IaCall& call) {
    if (auto error = check_arity(call, "reverse", 2, 2)) return std::move(*error);
    const Term source = arg_value(call, 0);
    const Term target = arg_value(call, 1);
    if (source.is_list()) {
      if (!target.is_var() && !target.is_list())
        return wrong_argument(
            "reverse", "last argument '" + to_string(target) + "' must be a list or a variable.");
      Term tail;
      std::vector<Term> items = list_items(source, &tail);
      std::reverse(items.begin(), items.end());
      return truth(unify_value(call, Term::list(items, tail), 1));
    }
    if (!target.is_var() && !target.is_string())
      return wrong_argument(
          "reverse", "last argument '" + to_string(target) + "' must be a string or a variable.");
    if (!source.is_string())
      return wrong_argument("reverse", "first argument of .reverse '" + to_string(source) +
                                           "' must be a string or a list");
    std::u16string text = to_java(source.string_value());
    std::reverse(text.begin(), text.end());
    // StringBuilder.reverse keeps surrogate pairs in order.
    for (std::size_t i = 0; i + 1 < text.size(); ++i)
      if (text[i] >= 0xDC00 && text[i] < 0xE000 && text[i + 1] >= 0xD800 && text[i + 1] < 0xDC00) {
        std::swap(text[i], text[i + 1]);
        ++i;
      }
    return truth(unify_value(call, Term::string(from_java(text)), 1));
  });
}

}  // namespace teamd::stdlib
