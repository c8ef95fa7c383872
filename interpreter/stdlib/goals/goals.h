// The goals family: inspecting and managing desires and intentions.
#pragma once

#include "agent/intention.h"
#include "agent/internal_action.h"

namespace teamd {
void register_intend(IaRegistry& registry);     // .intend .desire .intention .current_intention
void register_drop_goal(IaRegistry& registry);  // .succeed_goal .fail_goal .drop_desire ...
void register_suspend(IaRegistry& registry);    // .suspend .resume .suspended
void register_signal(IaRegistry& registry);     // .signal
void register_done(IaRegistry& registry);       // .done (goal conditions, sub-plans)
}  // namespace teamd
