// Where teamd finds its AgentSpeak libraries (teamwork.asl) and which C++ environments
// the command installs (the NXT bridge's, when built).
#pragma once

#include <string>
#include <vector>

namespace teamd {

class Runtime;

// $TEAMD_PATH entries (colon-separated), then the installed/source library folder.
std::vector<std::string> library_paths();

// Registers the environments the command knows (e.g. the NXT bridge's).
void install_environments(Runtime& runtime, bool fake_nxt);

}  // namespace teamd
