// .fail and .fail(A1, ..., An) (Jason's fail.java). Without arguments the action simply
// fails (error(ia_failed), error_msg("")). With arguments it fails like a JasonException:
// error(internal_action), error_msg(M) where M is the content of the first error_msg(M)
// argument (its printed text when not a string) or "fail", and every other argument as a
// further annotation of the failure event.
#include "stdlib/misc/misc.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_fail(IaRegistry& registry) {
  registry.add(".fail", [](IaCall& call) {
    if (call.arity() == 0) return IaResult::fail();
    std::vector<Term> args;
    // Standalone: the annotations end up in a failure event, away from these bindings.
    for (std::size_t i = 0; i < call.arity(); ++i) args.push_back(call.arg(i));
    std::string message = "fail";
    std::size_t message_arg = args.size();
    for (std::size_t i = 0; i < args.size(); ++i) {
      const Term& t = args[i];
      if (t.is_structure() && t.functor() == atoms::error_msg && t.arity() > 0) {
        message = plain_text(t.arg(0));
        message_arg = i;
        break;
      }
    }
    Failure failure{intern("internal_action"), std::move(message), {}};
    for (std::size_t i = 0; i < args.size(); ++i)
      if (i != message_arg) failure.annots.push_back(args[i]);
    return IaResult::fail(std::move(failure));
  });
}

}  // namespace teamd::stdlib
