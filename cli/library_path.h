// Where teamd finds its AgentSpeak libraries (teamwork.asl, the test harness). The
// environments the command installs are in cli/environments.h.
#pragma once

#include <string>
#include <vector>

namespace teamd {

// $TEAMD_PATH entries (colon-separated), then teamd's own library folder: DATADIR/teamd
// beside the executable (BINDIR/../share/teamd once installed, wherever the tree was put),
// else the source tree's teamwork/ (a build tree's teamd).
std::vector<std::string> library_paths();

// teamd's own library folder (the last of library_paths()); empty when there is none.
std::string library_dir();

// The folder of test_assert.asl (`teamd test`): DATADIR/teamd/testing beside the
// executable, else the source tree's testing/; empty when neither exists.
std::string testing_dir();

}  // namespace teamd
