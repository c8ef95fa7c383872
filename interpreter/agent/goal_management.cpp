// Dropping, succeeding and failing goals and intentions (.succeed_goal, .fail_goal,
// .drop_desire, .drop_intention ...), as Jason's Intention.dropGoal does.
#include <algorithm>

#include "agent/agent.h"
#include "agent/reasoning_cycle.h"
#include "logic/unify.h"

namespace teamd {
namespace {

bool goal_matches(const Term& goal, const Trigger& trigger) {
  if (trigger.op != TriggerOp::add || trigger.type != TriggerType::achieve) return false;
  Bindings env;
  env.allocate(var_span(goal) + var_span(trigger.literal));
  return unify(goal, 0, trigger.literal, var_span(goal), env);
}

}  // namespace

void Agent::drop_intention(const IntentionPtr& intention) {
  if (!intention) return;
  intention->state = IntentionState::done;
  ++intention->wait_token;
  intentions_.erase(intention->id);
  running_.erase(std::remove(running_.begin(), running_.end(), intention), running_.end());
  events_.erase(std::remove_if(events_.begin(), events_.end(),
                               [&](const Event& e) { return e.intention == intention; }),
                events_.end());
  if (atomic_ == intention) atomic_ = nullptr;
  if (intention->fork) {
    // A dropped branch no longer counts for its fork point.
    auto join = intention->fork;
    if (!join->done && join->pending > 0) --join->pending;
  }
}

void Agent::fail_intention(const IntentionPtr& intention, Failure failure) {
  fail_step(intention, std::move(failure));
}

int Agent::drop_goal(const Term& goal, DropMode mode) {
  int matched = 0;
  // Goals not started yet: still events.
  for (auto it = events_.begin(); it != events_.end();) {
    if (!goal_matches(goal, it->trigger)) {
      ++it;
      continue;
    }
    ++matched;
    if (mode == DropMode::fail) {
      it->trigger.op = TriggerOp::remove;
      it->trigger.literal = goal;
      ++it;
      continue;
    }
    IntentionPtr waiting = it->intention;
    it = events_.erase(it);
    if (waiting && mode == DropMode::succeed) {
      if (IntendedMeans* top = waiting->top()) top->advance();
      ++waiting->wait_token;
      requeue(waiting);
    } else if (waiting) {
      drop_intention(waiting);
    }
  }
  std::vector<IntentionPtr> all;
  for (auto& [id, intention] : intentions_) all.push_back(intention);
  for (const IntentionPtr& intention : all) {
    auto& stack = intention->stack;
    std::size_t lowest = stack.size();
    for (std::size_t d = 0; d < stack.size(); ++d)
      if (goal_matches(goal, stack[d]->trigger)) {
        lowest = d;
        break;
      }
    if (lowest == stack.size()) continue;
    ++matched;
    const bool is_current = intention == current_;
    if (mode == DropMode::drop) {
      drop_intention(intention);
      continue;
    }
    while (stack.size() > lowest) stack.pop_back();
    ++intention->wait_token;
    running_.erase(std::remove(running_.begin(), running_.end(), intention), running_.end());
    events_.erase(std::remove_if(events_.begin(), events_.end(),
                                 [&](const Event& e) { return e.intention == intention; }),
                  events_.end());
    if (stack.empty()) {
      drop_intention(intention);
      continue;
    }
    if (mode == DropMode::succeed) {
      // The caller's !g step is done; the current intention's own step does it on return.
      if (!is_current) {
        stack.back()->advance();
        ReasoningCycle(*this).clear_intention(intention);
        if (intention->state != IntentionState::done) requeue(intention);
      }
      continue;
    }
    // fail: the -!g event of the goal itself, or of a goal below it.
    bool handled = false;
    if (plans_.has_candidates(TriggerOp::remove, TriggerType::achieve, goal)) {
      push_event(Event{Trigger{TriggerOp::remove, TriggerType::achieve, goal}, intention,
                              false, stack.size()});
      handled = true;
    } else {
      for (std::size_t d = stack.size(); d-- > 0;) {
        const Trigger& t = stack[d]->trigger;
        if (t.type == TriggerType::achieve && t.op == TriggerOp::add &&
            plans_.has_candidates(TriggerOp::remove, TriggerType::achieve, t.literal)) {
          push_event(Event{Trigger{TriggerOp::remove, TriggerType::achieve, t.literal},
                                  intention, false, d});
          handled = true;
          break;
        }
      }
    }
    if (handled) {
      intention->state = IntentionState::waiting_event;
    } else {
      drop_intention(intention);
    }
  }
  return matched;
}

}  // namespace teamd
