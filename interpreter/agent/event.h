// Events: a trigger and, for internal events (subgoals, belief changes from a plan), the
// intention that waits for it. External events (percepts, messages, !!g) have none.
#pragma once

#include <optional>

#include "agent/intention.h"
#include "program/plan.h"

namespace teamd {

struct Event {
  Event(Trigger t, IntentionPtr i = nullptr, bool returns = false,
        std::optional<std::size_t> depth = std::nullopt)
      : trigger(std::move(t)),
        intention(std::move(i)),
        returns_bindings(returns),
        failure_depth(depth) {}

  Trigger trigger;                           // literal resolved (standalone term)
  IntentionPtr intention;                    // null for external events
  bool returns_bindings = false;             // achieve/test subgoal: the plan's result unifies back
  std::optional<std::size_t> failure_depth;  // -!g events: see IntendedMeans::handles_failure_at
  std::uint64_t sequence = 0;                // order of addition (for .wait(+Event))
};

}  // namespace teamd
