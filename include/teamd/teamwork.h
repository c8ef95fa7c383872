// The teamwork library's C++ internal actions (library teamd::teamwork): teamwork.missing,
// teamwork.cover and teamwork.mission_ms, which teamwork.asl uses when they are registered.
#pragma once

#include <teamd/internal_actions.h>

namespace teamd {

// Registers teamwork.missing, teamwork.cover and teamwork.mission_ms (their contracts:
// teamwork/teamwork_actions.h). Call once, before agents run, e.g.
// `register_teamwork_actions(mas.internal_actions());`.
void register_teamwork_actions(ActionRegistry& registry);

}  // namespace teamd
