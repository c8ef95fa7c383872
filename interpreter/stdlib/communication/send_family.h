// The communication family: .send and .broadcast.
#pragma once

#include "agent/internal_action.h"

namespace teamd {
void register_send(IaRegistry& registry);
}  // namespace teamd
