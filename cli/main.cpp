// The teamd command: `teamd FILE.mas2j|FILE.asl [options]` runs a MAS; `teamd check` validates.
#include <cstdio>
#include <string>
#include <vector>

#include "check.h"

int main(int argc, char** argv) {
  (void)argv;
  if (argc < 2) {
    std::fputs("usage: teamd FILE.mas2j [--threads N] [--speed X]\n", stderr);
    return 2;
  }
  if (std::string(argv[1]) == "check")
    return teamd::run_check(std::vector<std::string>(argv + 2, argv + argc));
  return 2;
}
