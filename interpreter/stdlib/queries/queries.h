// The queries family: .findall .setof .count .eval, each running a logical formula over
// the caller's bindings (through SolutionCollector) without keeping the query's bindings.
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

void register_findall(IaRegistry& registry);
void register_setof(IaRegistry& registry);
void register_count(IaRegistry& registry);
void register_eval(IaRegistry& registry);

}  // namespace teamd::stdlib
