// `teamd FILE.mas2j|FILE.asl [options]`: loads and runs a multi-agent system.
#pragma once

#include <string>
#include <vector>

namespace teamd {

// Returns the process exit status: 0 after .stopMAS (or idleness), 2 on bad input,
// 124 when --max-time ends the run, 130/143 on SIGINT/SIGTERM.
int run_mas(const std::vector<std::string>& args);

}  // namespace teamd
