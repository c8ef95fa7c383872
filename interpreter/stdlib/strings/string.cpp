// .string(T) (Jason's string.java): true when T is a string.
#include "stdlib/strings/strings.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_string(IaRegistry& registry) {
  registry.add(".string", [](IaCall& call) {
    if (auto error = check_arity(call, "string", 1, 1)) return std::move(*error);
    return truth(arg_value(call, 0).is_string());
  });
}

}  // namespace teamd::stdlib
