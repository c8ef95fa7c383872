// Checks of a parsed .mas2j that need no agent source: the number of agents against the
// MAS's budget (`#100000000` clones), clone-name clashes (`ok #3; ok1 ok.asl`), an
// infrastructure teamd does not run. Shared by Runtime::load and `teamd check`. Pure.
#pragma once

#include <cstddef>
#include <vector>

#include "program/mas_project.h"
#include "syntax/diagnostics.h"

namespace teamd {

// Errors (too many agents, a name declared twice) and warnings (infrastructure), each at
// the declaration's file:line:column.
std::vector<Diagnostic> check_project(const MasProject& project, std::size_t max_agents);

}  // namespace teamd
