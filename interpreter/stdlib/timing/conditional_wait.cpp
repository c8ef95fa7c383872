// Starting a conditional .wait: registers it with the agent, plus its timeout timer.
#include "stdlib/timing/timing.h"

namespace teamd {

IaResult start_conditional_wait(IaCall& call, WaitCondition condition, double timeout_ms) {
  ActionContext& agent = call.agent();
  Intention& intention = *call.intention();
  const std::uint64_t token = agent.suspend(intention, IntentionState::waiting_condition);
  ConditionalWait wait;
  wait.intention_id = intention.id;
  wait.token = token;
  wait.trigger = std::move(condition.trigger);
  wait.formula = std::move(condition.formula);
  wait.after_sequence = agent.event_sequence();
  wait.started_ms = condition.started_ms;
  wait.elapsed_arg = condition.elapsed_arg;
  agent.add_conditional_wait(std::move(wait));
  if (timeout_ms >= 0) {
    const std::uint64_t id = intention.id;
    agent.after(timeout_ms, [id, token](ActionContext& a) { a.time_out_wait(id, token); });
  }
  return IaResult::suspend();
}

}  // namespace teamd
