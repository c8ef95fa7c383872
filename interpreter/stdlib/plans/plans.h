// The plans family: the plan library as data.
#pragma once

#include "agent/internal_action.h"

namespace teamd {
void register_plan_library(IaRegistry& registry);  // .add_plan .remove_plan .relevant_plans ...
}  // namespace teamd
