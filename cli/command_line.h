// The teamd command line (CLI11): `teamd [run] FILE [options]`, `teamd check FILE...`,
// `teamd test FILE|DIR... [options]`, `--help`, `--help-all`, `--version`.
#pragma once

namespace teamd {

// Parses argv, runs the subcommand and returns the process exit status. Bad usage prints
// `teamd: WHY` and where to find the usage to stderr and returns 2; --help and --version
// print to stdout and return 0. `teamd FILE ...` (no subcommand) is `teamd run FILE ...`.
int run_command_line(int argc, char** argv);

}  // namespace teamd
