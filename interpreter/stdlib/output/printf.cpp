// .printf(Format, T1, ..., Tn) (Jason's printf.java): Java's String.format with the
// arguments converted as Jason does (numbers as Double: use %.0f, not %d), printed as one
// line. A format that Java rejects is a Java exception (error(unknown)).
#include "agent/action_context.h"
#include "stdlib/output/java_format.h"
#include "stdlib/output/output.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_printf(IaRegistry& registry) {
  registry.add(".printf", [](IaCall& call) {
    if (call.arity() == 0) return java_exception();  // args[0] out of bounds in Jason
    const Term format = arg_value(call, 0);
    // printf.java has a checkArguments but never calls it: a non-string is a cast error.
    if (!format.is_string()) return java_exception();
    std::vector<Term> args;
    for (std::size_t i = 1; i < call.arity(); ++i) args.push_back(arg_value(call, i));
    auto text = java_format(format.string_value(), args);
    if (!text) return java_exception();
    call.agent().print(*text);
    return IaResult::success();
  });
}

}  // namespace teamd::stdlib
