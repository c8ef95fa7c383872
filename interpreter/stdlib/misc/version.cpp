// .version(V) (Jason's version.java): V = the Jason version as a string.
#include "stdlib/misc/misc.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_version(IaRegistry& registry) {
  registry.add(".version", [](IaCall& call) {
    if (auto error = check_arity(call, "version", 1, 1)) return std::move(*error);
    return truth(unify_arg(call, 0, Term::string(kJasonVersion)));
  });
}

}  // namespace teamd::stdlib
