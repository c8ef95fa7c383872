// Library search path and environment registration for the command.
#include "cli/library_path.h"

#include <cstdlib>
#include <sstream>

#include "mas/runtime.h"

#ifndef TEAMD_LIBRARY_DIR
#define TEAMD_LIBRARY_DIR ""
#endif

namespace teamd {

std::vector<std::string> library_paths() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("TEAMD_PATH")) {
    std::stringstream in(env);
    std::string item;
    while (std::getline(in, item, ':'))
      if (!item.empty()) paths.push_back(item);
  }
  if (std::string(TEAMD_LIBRARY_DIR).size()) paths.push_back(TEAMD_LIBRARY_DIR);
  return paths;
}

void install_environments(Runtime& runtime, bool fake_nxt) {
  (void)runtime;
  (void)fake_nxt;
}

}  // namespace teamd
