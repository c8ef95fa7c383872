// .length(ListOrString, N) (Jason's length.java): the number of elements of a list, set, queue
// or map (a
// tail variable counts as one more element's place: [a|T] has length 1, as in Jason's
// ListTermImpl.size) or of UTF-16 units of a string; fails for anything else.
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "terms/collection.h"

namespace teamd::stdlib {

namespace {

std::optional<std::size_t> jason_size(const Term& t) {
  if (t.is_list()) return list_items(t).size();
  if (t.is_string()) return to_java(t.string_value()).size();
  if (t.is_object()) return collection_of(t).size();  // a set, queue or map
  return std::nullopt;
}

}  // namespace

void register_length(IaRegistry& registry) {
  registry.add(".length", [](IaCall& call) {
    if (auto error = check_arity(call, "length", 2, 2)) return std::move(*error);
    const auto size = jason_size(arg_value(call, 0));
    if (!size) return IaResult::fail();
    return truth(unify_arg(call, 1, Term::number(static_cast<double>(*size))));
  });
}

}  // namespace teamd::stdlib
