// .signal(Event[, type_signal]) (Jason's signal.java): posts Event ({+b}, {+!g}, a trigger
// string) as an external event, with source(self) when it names no source; type_signal
// makes it a signal (Jason's TEType.signal, handled by +b plans): a belief-type event
// annotated `signal`, as a received signal message is.
#include "agent/action_context.h"
#include "agent/plan_text.h"
#include "stdlib/goals/goals.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

IaResult signal(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "signal", 1, 2)) return std::move(*error);
  auto trigger = trigger_from_term(call.arg(0));
  if (!trigger)
    return stdlib::wrong_argument("signal", "first argument must be an event, e.g. {+b}");
  Trigger event = *trigger;
  if (call.arity() == 2 && to_string(call.arg(1)) == "type_signal") {
    event.type = TriggerType::belief;
    event.literal =
        with_annots(event.literal, add_annot(event.literal.annots(), Term::atom(intern("signal"))));
  }
  if (!has_source(event.literal))
    event.literal = with_annots(
        event.literal, add_annot(event.literal.annots(),
                                 Term::structure(atoms::source, {Term::atom(atoms::self)})));
  call.agent().add_external_event(std::move(event));
  return IaResult::success();
}

}  // namespace

void register_signal(IaRegistry& registry) { registry.add(".signal", signal); }

}  // namespace teamd
