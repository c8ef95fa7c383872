// .internal_action(T) (Jason's internal_action.java): true when T is an internal action
// literal, such as .print(a) or lib.act(1) (its functor starts with or holds a '.').
#include "stdlib/support/ia_support.h"
#include "stdlib/types/types.h"

namespace teamd::stdlib {

void register_internal_action(IaRegistry& registry) {
  registry.add(".internal_action", [](IaCall& call) {
    if (auto error = check_arity(call, "internal_action", 1, 1)) return std::move(*error);
    const Term t = arg_value(call, 0);
    return truth(t.is_literal() && !t.is_nil() && is_internal_action_name(t.functor()));
  });
}

}  // namespace teamd::stdlib
