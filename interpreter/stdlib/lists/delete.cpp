// .delete (Jason's delete.java), three forms:
//   .delete(Index, ListOrString, Result) and .delete(Start, End, ListOrString, Result):
//       without the element at Index / the elements in [Start, End) (a string with bad
//       indices is left as it was);
//   .delete(Pattern, String, Result): String with every match of the regular expression
//       Pattern removed (a non-string second argument is used as its printed text);
//   .delete(Element, List, Result): without every element that unifies with Element;
//       bindings made by a match constrain the next matches (Jason reuses the unifier),
//       and are not kept after the action.
#include "logic/unify.h"
#include "stdlib/lists/java_regex.h"
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

Term delete_range_from_list(const Term& list, int start, int end) {
  std::vector<Term> kept;
  int i = 0;
  for (const Term& t : list_items(list)) {
    if (i < start || i >= end) kept.push_back(t);
    ++i;
  }
  return Term::list(kept);
}

Term delete_range_from_string(const Term& s, int start, int end) {
  const std::u16string text = to_java(s.string_value());
  const int n = static_cast<int>(text.size());
  if (start < 0 || start > n || end < 0 || end > n) return s;  // StringIndexOutOfBounds: unchanged
  return Term::string(from_java(text.substr(0, static_cast<std::size_t>(start))) +
                      from_java(text.substr(static_cast<std::size_t>(end))));
}

}  // namespace

void register_delete(IaRegistry& registry) {
  registry.add(".delete", [](IaCall& call) {
    if (auto error = check_arity(call, "delete", 3, 4)) return std::move(*error);
    const Term a0 = arg_value(call, 0);
    const Term a1 = arg_value(call, 1);
    if (a0.is_number()) {
      std::size_t next = 1;
      const int start = java_int(a0.number_value());
      int end = start + 1;
      if (call.arity() == 4 && a1.is_number()) {
        next = 2;
        end = java_int(a1.number_value());
      }
      const Term source = arg_value(call, next);
      if (source.is_string())
        return truth(unify_arg(call, next + 1, delete_range_from_string(source, start, end)));
      if (source.is_list())
        return truth(unify_arg(call, next + 1, delete_range_from_list(source, start, end)));
    }
    if (a0.is_string()) {
      const std::string text = a1.is_string() ? std::string(a1.string_value()) : to_string(a1);
      auto result = java_replace_all(text, a0.string_value(), "");
      if (!result) return java_exception();
      return truth(unify_arg(call, 2, Term::string(*result)));
    }
    if (a1.is_list()) {
      Bindings& env = call.env();
      const Bindings::Mark mark = env.mark();
      std::vector<Term> kept;
      for (const Term& t : list_items(a1))
        if (!unify(call.raw_arg(0), call.offset(), t, 0, env)) kept.push_back(t);
      env.undo(mark);
      // Elements were copied before the undo, so they keep the caller's variables free.
      return truth(unify_arg(call, 2, Term::list(kept)));
    }
    return jason_exception("Incorrect use of the internal action '.delete' (see documentation).");
  });
}

}  // namespace teamd::stdlib
