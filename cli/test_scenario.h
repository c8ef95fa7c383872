// Scenario tests of a whole project (`@[test, mas2j("team.mas2j")]`): the test's run loads the
// project's agents beside the test agent, and a project agent's .stopMAS is reported to it.
#pragma once

#include <string>

#include "program/mas_project.h"

namespace teamd {

class Runtime;

struct ScenarioOptions {
  std::string mas2j;      // the project, relative to the test file's folder
  bool fake_nxt = false;  // @[test, ..., fake_nxt]: every bound robot an in-process fake NXT
};

// Parses the project and installs its environments into `runtime` (before load()). Returns
// an error text ("" when all is well); `project` is the parsed project.
std::string prepare_scenario(Runtime& runtime, const std::string& test_file,
                             const ScenarioOptions& options, MasProject& project);

// .stopMAS from an agent other than `test_agent` does not end the run: the test agent gets
// the percept mas_stopped(Agent, ExitStatus) (after the call's delay), and every agent goes
// on, so the test can ask them for their final beliefs. The test agent's own .stopMAS stops.
void report_stop_mas_to(Runtime& runtime, const std::string& test_agent);

}  // namespace teamd
