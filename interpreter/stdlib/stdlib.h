// Jason's standard library of internal actions, registered into an IaRegistry.
// docs/stdlib.md lists every name of Jason's library with its status here.
#pragma once

#include "agent/internal_action.h"

namespace teamd {

// Registers every standard internal action (`.print`, `.member`, `.send` ...).
void register_standard_library(IaRegistry& registry);

}  // namespace teamd
