// .wait(+Event) and .wait(Formula): waits re-checked after each cycle, so a waiting
// intention never blocks the agent.
#include <algorithm>

#include "agent/agent.h"
#include "agent/reasoning_cycle.h"
#include "logic/unify.h"

namespace teamd {
namespace {

// Binds the plan's variables named as in `pattern` (parsed from text, so it lost the link
// to the plan's variables) to what the event gave them.
void bind_by_name(IntendedMeans& means, const Term& pattern, const Bindings& env) {
  if (!means.plan) return;
  std::vector<std::pair<AtomId, std::uint32_t>> names;
  std::function<void(const Term&)> collect = [&](const Term& t) {
    if (t.is_var()) {
      names.emplace_back(t.var_name(), t.var_index());
    } else if (t.is_structure()) {
      for (const Term& a : t.args()) collect(a);
      collect(t.annots());
    } else if (t.is_cons()) {
      collect(t.head());
      collect(t.tail());
    }
  };
  collect(pattern);
  for (const auto& [name, index] : names) {
    const auto& plan_names = means.plan->var_names;
    for (std::uint32_t i = 0; i < plan_names.size(); ++i) {
      if (plan_names[i] != name || name == atoms::anonymous) continue;
      Term value = resolve(Term::var(index, name), 0, env);
      const std::uint32_t span = var_span(value);
      const std::uint32_t offset = span ? means.env.allocate(span) : 0;
      unify(Term::var(i, name), 0, value, offset, means.env);
    }
  }
}

}  // namespace

void Agent::push_event(Event event) {
  event.sequence = ++state_.event_sequence;
  if (plans_.has_goal_state_plans() && event.trigger.op == TriggerOp::add &&
      event.trigger.type == TriggerType::achieve) [[unlikely]]
    goal_state(event.trigger, "pending");
  state_.events.push_back(std::move(event));
}

void ReasoningCycle::check_conditional_waits() {
  if (state_.conditional_waits.empty()) return;
  std::vector<ConditionalWait> waits;
  waits.swap(state_.conditional_waits);
  for (ConditionalWait& wait : waits) {
    IntentionPtr intention = state_.find_intention(wait.intention_id);
    if (!intention || intention->wait_token != wait.token) continue;  // dropped or done
    IntendedMeans* means = intention->top();
    bool met = false;
    if (wait.trigger) {
      for (const Event& e : state_.events) {
        if (e.sequence <= wait.after_sequence) continue;
        if (e.trigger.op != wait.trigger->op || e.trigger.type != wait.trigger->type) continue;
        Bindings env;
        const std::uint32_t pattern_vars = var_span(wait.trigger->literal);
        env.allocate(pattern_vars + var_span(e.trigger.literal));
        if (unify(wait.trigger->literal, 0, e.trigger.literal, pattern_vars, env)) {
          if (means) bind_by_name(*means, wait.trigger->literal, env);
          met = true;
          break;
        }
      }
      if (!met && !state_.events.empty()) wait.after_sequence = state_.events.back().sequence;
    } else if (means) {
      Query q(agent_, means->env, wait.formula, 0, agent_.settings().query_limits);
      met = q.next();
    }
    if (!met) {
      state_.conditional_waits.push_back(std::move(wait));
      continue;
    }
    const double elapsed = agent_.host().clock().now_ms() - wait.started_ms;
    const bool elapsed_arg = wait.elapsed_arg;
    agent_.resume(wait.intention_id, wait.token, [elapsed, elapsed_arg](IntendedMeans& m) {
      const Step* step = m.current_step();
      if (elapsed_arg && step && step->term.arity() >= 3)
        unify(step->term.arg(2), 0, Term::number(elapsed), 0, m.env);
      return true;
    });
  }
}

void Agent::time_out_wait(std::uint64_t intention_id, std::uint64_t token) {
  auto it = std::find_if(
      state_.conditional_waits.begin(), state_.conditional_waits.end(),
      [&](const ConditionalWait& w) { return w.intention_id == intention_id && w.token == token; });
  if (it == state_.conditional_waits.end()) return;
  const ConditionalWait wait = *it;
  state_.conditional_waits.erase(it);
  if (wait.elapsed_arg) {
    const double elapsed = host_.clock().now_ms() - wait.started_ms;
    resume(intention_id, token, [elapsed](IntendedMeans& m) {
      const Step* step = m.current_step();
      if (step && step->term.arity() >= 3)
        unify(step->term.arg(2), 0, Term::number(elapsed), 0, m.env);
      return true;
    });
    return;
  }
  fail_suspended(intention_id, token, Failure{intern("wait_timeout"), "timeout in .wait", {}});
}

}  // namespace teamd
