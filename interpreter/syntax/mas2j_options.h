// The agent options of a .mas2j ([verbose=2, events=requeue, ...]) checked against what teamd
// honours: each option Jason knows but teamd runs differently gets a warning at its position.
#pragma once

#include <cstdint>
#include <string>

#include "terms/term.h"

namespace teamd::syntax {

// The warning for agent option `key` = `value`, or "" when teamd honours it (Jason's default
// values, beliefs/goals/tro, teamd's own limits and plan trust).
std::string agent_option_warning(const std::string& key, const Term& value);

}  // namespace teamd::syntax
