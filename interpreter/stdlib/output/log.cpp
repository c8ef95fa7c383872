// .log(Level, T1, ..., Tn) (Jason's log.java): logs the joined arguments (as .print) at
// the level named by the first argument's functor: severe, warning, fine, finer, finest,
// anything else info. Jason's console shows INFO and above, so fine/finer/finest print
// nothing. A first argument that is not a literal is a Java cast error in Jason.
#include "agent/action_context.h"
#include "stdlib/output/output.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_log(IaRegistry& registry) {
  registry.add(".log", [](IaCall& call) {
    if (call.arity() == 0) return java_exception();
    const Term level = arg_value(call, 0);
    if (!level.is_literal() || level.is_nil()) return java_exception();
    const std::string_view name = atom_name(level.functor());
    const std::string line = join_for_print(call, 1);
    if (name != "fine" && name != "finer" && name != "finest") call.agent().print(line);
    return IaResult::success();
  });
}

}  // namespace teamd::stdlib
