// .concat(L1, ..., Ln, Result) (Jason's concat.java): with a list first, the lists
// appended (every argument but the last must be a list; the last a list or a variable);
// otherwise the texts of the arguments (strings raw, other terms printed) joined into a
// string. The result is the pattern of the final unification (un.unifies(result, last)).
#include "agent/action_context.h"
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {

void register_concat(IaRegistry& registry) {
  registry.add(".concat", [](IaCall& call) {
    if (call.arity() == 0) return java_exception();
    const std::size_t last = call.arity() - 1;
    const Term first = arg_value(call, 0);
    if (first.is_list()) {
      const Term target = arg_value(call, last);
      if (!target.is_var() && !target.is_list())
        return jason_exception("Last argument of concat '" + to_string(target) +
                               "'is not a list nor a variable.");
      if (last <= 1) return truth(unify_value(call, first, last));
      std::vector<Term> lists{first};
      for (std::size_t i = 1; i < last; ++i) {
        Term l = arg_value(call, i);
        if (!l.is_list())
          return wrong_argument("concat", "arg[" + std::to_string(i) + "] is not a list");
        lists.push_back(std::move(l));
      }
      // Every list but the last is copied (without a tail); the last one ends the result.
      std::vector<Term> items;
      const std::size_t max_items = call.agent().settings().max_list_length;
      for (std::size_t i = 0; i + 1 < lists.size(); ++i)
        for (Term& t : list_items(lists[i])) items.push_back(std::move(t));
      if (items.size() > max_items)  // (the last list is shared, not counted)
        return IaResult::error(".concat: the list would have more than " +
                                   std::to_string(max_items) + " elements (max_list_length)",
                               "list_too_long");
      return truth(unify_value(call, Term::list(items, lists.back()), last));
    }
    std::string text = plain_text(first);
    const std::size_t max_bytes = call.agent().settings().max_string_bytes;
    for (std::size_t i = 1; i < last && text.size() <= max_bytes; ++i)
      text += plain_text(arg_value(call, i));
    if (text.size() > max_bytes)  // string doubling ends here, not in std::bad_alloc
      return IaResult::error(".concat: the string would be longer than " +
                                 std::to_string(max_bytes) + " bytes (max_string_bytes)",
                             "string_too_long");
    const Term target = arg_value(call, last);
    if (!target.is_string() && !target.is_var())
      return truth(to_string(target) == text);  // Jason compares with its printed form
    return truth(unify_value(call, Term::string(text), last));
  });
}

}  // namespace teamd::stdlib
