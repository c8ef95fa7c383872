// .type(T, Type) (Jason's type.java): with Type bound, true when it names one of T's
// types; with Type free, backtracks over them in Jason's order (see jason_types()).
#include "stdlib/support/ia_support.h"
#include "stdlib/types/types.h"
#include "terms/term_order.h"

namespace teamd::stdlib {

void register_type(IaRegistry& registry) {
  registry.add(".type", [](IaCall& call) {
    if (auto error = check_arity(call, "type", 2, 2)) return std::move(*error);
    const std::vector<AtomId> types = jason_types(arg_value(call, 0));
    const Term wanted = arg_value(call, 1);
    if (!wanted.is_var()) {
      for (AtomId type : types)
        if (equal_terms(Term::atom(type), wanted)) return IaResult::success();
      return IaResult::fail();
    }
    const ArgRef target = arg_ref(call, 1);
    std::size_t next = 0;
    return IaResult::solutions(generator([types, target, next](Bindings& env) mutable {
      if (next >= types.size()) return false;
      unify_ref(env, target, Term::atom(types[next++]));
      return true;
    }));
  });
}

}  // namespace teamd::stdlib
