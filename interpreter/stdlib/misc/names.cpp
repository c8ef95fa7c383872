// .my_name(N) and .all_names(L) (Jason's my_name.java, all_names.java): the agent's name
// as an atom, and the names of all agents of the MAS as a list of atoms (in the
// runtime's order; Jason's comes from a hash map, so programs cannot rely on it).
#include "agent/action_context.h"
#include "stdlib/misc/misc.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_names(IaRegistry& registry) {
  registry.add(".my_name", [](IaCall& call) {
    if (auto error = check_arity(call, "my_name", 1, 1)) return std::move(*error);
    return truth(unify_arg(call, 0, Term::atom(call.agent().name_atom())));
  });
  registry.add(".all_names", [](IaCall& call) {
    if (auto error = check_arity(call, "all_names", 1, 1)) return std::move(*error);
    std::vector<Term> names;
    for (const std::string& name : call.agent().agent_names()) names.push_back(Term::atom(name));
    return truth(unify_arg(call, 0, Term::list(names)));
  });
}

}  // namespace teamd::stdlib
