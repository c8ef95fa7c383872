// .empty(ListOrString) (Jason's empty.java): true for [] and "".
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_empty(IaRegistry& registry) {
  registry.add(".empty", [](IaCall& call) {
    if (auto error = check_arity(call, "empty", 1, 1)) return std::move(*error);
    const Term t = arg_value(call, 0);
    return truth(t.is_nil() || (t.is_string() && t.string_value().empty()));
  });
}

}  // namespace teamd::stdlib
