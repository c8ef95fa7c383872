// The timing family: .wait in all its forms, .at.
#pragma once

#include "agent/action_context.h"
#include "agent/internal_action.h"

namespace teamd {

struct WaitCondition {
  std::optional<Trigger> trigger;
  Term formula;
  double started_ms = 0;
  bool elapsed_arg = false;
};

// Suspends the calling intention until the condition holds (or `timeout_ms` passes, when
// not negative).
IaResult start_conditional_wait(IaCall& call, WaitCondition condition, double timeout_ms);

void register_wait(IaRegistry& registry);
void register_at(IaRegistry& registry);  // at.cpp

}  // namespace teamd
