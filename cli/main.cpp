// The teamd command: `teamd FILE.mas2j|FILE.asl [options]` runs a MAS; `teamd check`
// validates sources; `teamd test` runs AgentSpeak unit tests.
#include <string>
#include <vector>

#include "check.h"
#include "run.h"
#include "test_command.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "check") return teamd::run_check({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "test") return teamd::run_tests({args.begin() + 1, args.end()});
  return teamd::run_mas(args);
}
