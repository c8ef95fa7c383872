// `teamd check FILE.asl|FILE.mas2j ...`: parses and validates everything reachable from
// the files (includes, every agent of a project) and prints the problems found.
#pragma once

#include <string>
#include <vector>

namespace teamd {

// Prints each diagnostic to stderr; returns 0 when there are no errors (warnings are
// allowed), 2 otherwise (also for bad usage).
int run_check(const std::vector<std::string>& args);

}  // namespace teamd
