// The teamd command: `teamd [run] FILE.mas2j|FILE.asl [options]` runs a MAS; `teamd check`
// validates sources; `teamd test` runs AgentSpeak unit tests (cli/command_line.cpp).
#include "cli/command_line.h"

int main(int argc, char** argv) { return teamd::run_command_line(argc, argv); }
