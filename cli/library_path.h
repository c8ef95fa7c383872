// Where teamd finds its AgentSpeak libraries (teamwork.asl). The environments the command
// installs are in cli/environments.h.
#pragma once

#include <string>
#include <vector>

namespace teamd {

// $TEAMD_PATH entries (colon-separated), then the installed/source library folder.
std::vector<std::string> library_paths();

}  // namespace teamd
