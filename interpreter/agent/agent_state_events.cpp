// Jason's agent-state events +jag_sleeping and +jag_awaking (a rule of the reasoning
// cycle's sense phase and of Agent::run between cycles).
#include "agent/reasoning_cycle.h"

namespace teamd {

// Jason's agent-state events, for agents with plans for them: +jag_sleeping when nothing is
// left to do (no event, message or running intention, none waiting for a timer or an
// action), +jag_awaking when a message or another event comes.
void ReasoningCycle::check_sleeping() {
  static const Term sleeping = Term::atom(intern("jag_sleeping"));
  if (!agent_.plans().has_candidates(TriggerOp::add, TriggerType::belief, sleeping)) return;
  for (const auto& [id, intention] : state_.intentions)
    if (intention->state == IntentionState::waiting_timer ||
        intention->state == IntentionState::waiting_action)
      return;
  state_.sleeping = true;
  agent_.add_external_event(Trigger{TriggerOp::add, TriggerType::belief, sleeping});
}

void ReasoningCycle::check_awaking() {
  static const AtomId sleeping = intern("jag_sleeping");
  static const Term awaking = Term::atom(intern("jag_awaking"));
  bool woken = state_.queued_messages.load(std::memory_order_relaxed) > 0;
  for (const Event& e : state_.events) {
    if (woken) break;
    woken = !(e.trigger.type == TriggerType::belief && e.trigger.literal.is_atom() &&
              e.trigger.literal.atom_id() == sleeping);
  }
  if (!woken) return;
  state_.sleeping = false;
  if (agent_.plans().has_candidates(TriggerOp::add, TriggerType::belief, awaking))
    agent_.add_external_event(Trigger{TriggerOp::add, TriggerType::belief, awaking});
}

}  // namespace teamd
