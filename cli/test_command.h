// `teamd test FILE|DIR ... [--timeout MS] [--junit FILE]`: runs the AgentSpeak unit tests
// (plans labelled @[test], Jason 3.3's idiom) of each file, each test in a fresh agent.
#pragma once

#include <string>
#include <vector>

namespace teamd {

// Prints one line per test and `N passed, N failed`; returns 0 when every test passed,
// 1 when one failed, 2 on bad input (usage, unreadable or unparseable files, no tests),
// 130/143 when interrupted.
int run_tests(const std::vector<std::string>& args);

}  // namespace teamd
