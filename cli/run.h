// `teamd [run] FILE.mas2j|FILE.asl [options]`: loads and runs a multi-agent system.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "cli/distributed.h"
#include "cli/environments.h"
#include "mas/runtime.h"

namespace teamd {

// What the command line asks of a run (cli/command_line.cpp parses and validates it).
struct RunOptions {
  std::string file;
  RuntimeOptions runtime;
  EnvironmentOptions environments;
  std::size_t max_memory_mib = 0;  // 0: the watchdog's default (default_max_memory_mib)
  bool stats = false;  // --stats: one line of figures on stderr at exit (cli/run_stats.h)
  DistributedOptions distributed;      // --host, --broker ...: one host of a MAS on several
  std::optional<std::string> inspect;  // --inspect [[HOST:]PORT] (cli/inspect.h)
  std::string inspect_token;           // --inspect-token T
  bool inspect_control = false;        // --inspect-control
};

// Returns the process exit status: 0 after .stopMAS (or idleness), 2 on bad input,
// 124 when --max-time ends the run, 130/143 on SIGINT/SIGTERM.
int run_mas(RunOptions options);

}  // namespace teamd
