// The output family: .print .println .printf .puts .log. Every call prints at most one
// line through Agent::print (Jason logs it at INFO level as "[agent] text").
#pragma once

#include <string>

#include "agent/internal_action.h"

namespace teamd::stdlib {

void register_print(IaRegistry& registry);  // .print and .println
void register_printf(IaRegistry& registry);
void register_puts(IaRegistry& registry);
void register_log(IaRegistry& registry);

// The text of arguments [first, arity) as .print joins them: strings raw, unbound
// variables as "X<no-value>", everything else as Jason prints it; no separator.
std::string join_for_print(const IaCall& call, std::size_t first);

}  // namespace teamd::stdlib
