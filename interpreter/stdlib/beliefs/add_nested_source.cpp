// .add_nested_source(L, S, R) (Jason's add_nested_source.java): R = L with its sources
// nested under source(S): p[source(a),x] with S = b gives p[source(b)[source(a)],x];
// lists element by element; other terms unchanged.
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_add_nested_source(IaRegistry& registry) {
  registry.add(".add_nested_source", [](IaCall& call) {
    if (auto error = check_arity(call, "add_nested_source", 3, 3)) return std::move(*error);
    return truth(unify_value(call, add_nested_source(arg_value(call, 0), arg_value(call, 1)), 2));
  });
}

}  // namespace teamd::stdlib
