// Events: a trigger and, for internal events (subgoals, belief changes from a plan), the
// intention that waits for it. External events (percepts, messages, !!g) have none.
#pragma once

#include <optional>

#include "agent/intention.h"
#include "program/plan.h"

namespace teamd {

struct Event {
  Trigger trigger;          // literal resolved (standalone term)
  IntentionPtr intention;   // null for external events
  bool returns_bindings = false;  // achieve/test subgoal: the plan's result unifies back
  std::optional<std::size_t> failure_depth;  // -!g events: see IntendedMeans::handles_failure_at
};

}  // namespace teamd
