// step_term_too_big: one bound_size count per step that builds a term; budget_of.
#include "agent/budgets.h"

#include <array>
#include <string>

#include "logic/term_size.h"

namespace teamd {

std::optional<Failure> step_term_too_big(const Step& step, const Bindings& env, std::size_t limit) {
  switch (step.kind) {
    case StepKind::action:
    case StepKind::internal_action:
    case StepKind::achieve:
    case StepKind::achieve_new_focus:
    case StepKind::test:
    case StepKind::add_belief:
    case StepKind::add_belief_front:
    case StepKind::add_belief_end:
    case StepKind::add_belief_new_focus:
    case StepKind::remove_belief:
    case StepKind::remove_belief_new_focus:
    case StepKind::replace_belief:
      break;
    default:
      return std::nullopt;
  }
  if (step.term.is_plain() && step.term.size() <= limit)
    return std::nullopt;  // most steps: no bindings
  if (bound_size(step.term, 0, env, limit) <= limit) return std::nullopt;
  return Failure{
      intern("term_too_big"),
      "the term of this step has more than " + std::to_string(limit) +
          " nodes when printed, compared or copied (shared parts count each time they are "
          "reached; max_term_size)",
      {}};
}

std::optional<AtomId> budget_of(const Failure& failure) {
  static const std::array<AtomId, 9> budgets{
      intern("intention_too_deep"), intern("intention_limit"), intern("string_too_long"),
      intern("list_too_long"),      intern("loop_limit"),      intern("event_queue_full"),
      intern("mailbox_full"),       intern("message_too_big"), intern("term_too_big")};
  for (AtomId id : budgets)
    if (failure.error == id) return id;
  // The solver's limits (max_query_steps, max_query_size) fail a step as Jason's errors in a
  // formula do (internal_action); their text names them.
  if (failure.message.starts_with("query exceeded ") &&
      failure.message.find("(runaway recursion?)") != std::string::npos)
    return intern("query_limit");
  if (failure.message.find("its limit (--max-agents)") != std::string::npos)
    return intern("max_agents");
  return std::nullopt;
}

}  // namespace teamd
