// .print(T1, ..., Tn) and .println(T1, ..., Tn) (Jason's print.java / println.java): the
// arguments joined without a separator, printed as one line. Jason only differs between
// the two when the agent's verbose option is 0 (Jason's log level WARNING): then the text goes
// out without prefix and only .println adds a newline. Always succeeds.
#include "agent/action_context.h"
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
  // Jason's verbose=0 (log level WARNING): the text goes to stdout as it is, without the
  // "[agent] " prefix, and only .println ends the line.
  auto print = [](IaCall& call, bool newline) {
    if (call.agent().settings().verbose == 0) {
      call.agent().print_text(join_for_print(call, 0) + (newline ? "\n" : ""));
    } else {
      call.agent().print(join_for_print(call, 0));
    }
    return IaResult::success();
  };
  registry.add(".print", [print](IaCall& call) { return print(call, false); });
  registry.add(".println", [print](IaCall& call) { return print(call, true); });
}

}  // namespace teamd::stdlib
