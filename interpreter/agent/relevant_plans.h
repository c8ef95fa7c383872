// Jason's relevant plans of a trigger: the plans whose trigger unifies with it, in library
// order; a variable literal (`{+!_}`) makes every plan of the same kind relevant.
#pragma once

#include <vector>

#include "agent/plan_library.h"

namespace teamd {

std::vector<PlanPtr> relevant_plans_of(const PlanLibrary& plans, const Trigger& trigger);

}  // namespace teamd
