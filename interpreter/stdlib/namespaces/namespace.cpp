// .namespace(NS) (Jason's namespace.java): true when NS is a namespace of the agent's
// belief base (`default`, and every one a belief or rule was put in); with NS free,
// backtracks over them.
#include "agent/action_context.h"
#include "stdlib/namespaces/namespaces.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_namespace(IaRegistry& registry) {
  registry.add(".namespace", [](IaCall& call) {
    if (auto error = check_arity(call, "namespace", 1, 1)) return std::move(*error);
    const Term ns = arg_value(call, 0);
    if (!ns.is_atom() && !ns.is_var())
      return wrong_argument("namespace", "first argument must be an atom or variable.");
    const BeliefBase& beliefs = call.agent().beliefs();
    if (ns.is_atom()) return truth(beliefs.has_namespace(ns.atom_id()));
    std::vector<AtomId> all;  // a local namespace (#Nname) is no variable's value (Jason)
    for (const AtomId name : beliefs.namespaces())
      if (atom_name(name)[0] != '#') all.push_back(name);
    const ArgRef arg = arg_ref(call, 0);
    std::size_t next = 0;
    return IaResult::solutions(generator([all = std::move(all), arg, next](Bindings& env) mutable {
      while (next < all.size())
        if (unify_ref(env, arg, Term::atom(all[next++]))) return true;
      return false;
    }));
  });
}

}  // namespace teamd::stdlib
