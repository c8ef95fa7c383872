// `teamd test FILE|DIR ... [--timeout MS] [--junit FILE]`: runs the AgentSpeak unit tests
// (plans labelled @[test], Jason 3.3's idiom) of each file, each test in a fresh agent.
#pragma once

#include <string>
#include <vector>

namespace teamd {

// What the command line asks of a test run (cli/command_line.cpp parses and validates it).
struct TestOptions {
  std::vector<std::string> inputs;  // .asl files and folders searched for them
  double timeout_ms = 5000;         // per test, unless its plan says @[test, timeout(MS)]
  double speed = 1;
  std::string junit;           // a JUnit XML report to write, when not empty
  std::string message_faults;  // for every test without its own @[test, message_faults("...")]
  bool verbose = false;        // the agents' log on stderr
};

// Prints one line per test and `N passed, N failed`; returns 0 when every test passed,
// 1 when one failed, 2 on bad input (unreadable or unparseable files, no tests),
// 130/143 when interrupted.
int run_tests(const TestOptions& options);

}  // namespace teamd
