// .print(T1, ..., Tn) and .println(T1, ..., Tn) (Jason's print.java / println.java): the
// arguments joined without a separator, printed as one line. Jason only differs between
// the two when the console log level is WARNING, which teamd does not model; always succeeds.
#include "agent/agent.h"
#include "stdlib/output/output.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {

std::string join_for_print(const IaCall& call, std::size_t first) {
  std::string line;
  for (std::size_t i = first; i < call.arity(); ++i) {
    const Term t = arg_value(call, i);
    if (t.is_string()) {
      line += t.string_value();
    } else {
      print_term(line, t);
      if (t.is_var()) line += "<no-value>";
    }
  }
  return line;
}

void register_print(IaRegistry& registry) {
  auto print = [](IaCall& call) {
    call.agent().print(join_for_print(call, 0));
    return IaResult::success();
  };
  registry.add(".print", print);
  registry.add(".println", print);
}

}  // namespace teamd::stdlib
