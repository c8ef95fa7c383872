// .wait(Ms), .wait(+Event), .wait(Formula), .wait(EventOrFormula, Timeout[, Elapsed]):
// the intention waits without blocking the agent's other intentions.
#include <cmath>

#include "agent/action_context.h"
#include "agent/plan_text.h"
#include "stdlib/timing/timing.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

IaResult wait(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".wait needs an argument", "wrong_arguments");
  ActionContext& agent = call.agent();
  Intention* intention = call.intention();
  if (!intention) return IaResult::error(".wait cannot be used in a formula");
  const Term what = call.arg(0);
  const auto not_finite = [](const Term& t) {
    return t.is_number() && !std::isfinite(t.number_value());
  };
  if (not_finite(what) || (call.arity() >= 2 && not_finite(call.arg(1)))) {
    return IaResult::error(".wait: the time must be a finite number of milliseconds, got " +
                               to_string(not_finite(what) ? what : call.arg(1)),
                           "wrong_arguments");
  }
  if (what.is_number()) {
    const std::uint64_t token = agent.suspend(*intention, IntentionState::waiting_timer);
    const std::uint64_t id = intention->id;
    agent.after(what.number_value(), [id, token](ActionContext& a) { a.resume(id, token); });
    return IaResult::suspend();
  }
  // Waiting for an event or a condition: checked after every cycle by the agent.
  auto trigger = trigger_from_term(what);
  double timeout = -1;
  if (call.arity() >= 2) {
    const Term t = call.arg(1);
    if (t.is_number()) timeout = t.number_value();
  }
  WaitCondition condition;
  if (trigger) {
    condition.trigger = *trigger;
  } else {
    condition.formula = call.raw_arg(0);
  }
  condition.started_ms = agent.clock().now_ms();
  condition.elapsed_arg = call.arity() >= 3;
  return start_conditional_wait(call, std::move(condition), timeout);
}

}  // namespace

void register_wait(IaRegistry& registry) { registry.add(".wait", wait); }

}  // namespace teamd
