// Library search path for the command.
#include "cli/library_path.h"

#include <cstdlib>
#include <sstream>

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

}  // namespace teamd
