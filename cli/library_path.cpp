// Library search path for the command: relative to the running executable first, so that an
// installed, staged (DESTDIR) or moved teamd finds the libraries installed with it.
#include "cli/library_path.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

#ifndef TEAMD_LIBRARY_DIR
#define TEAMD_LIBRARY_DIR ""
#endif
#ifndef TEAMD_TESTING_DIR
#define TEAMD_TESTING_DIR ""
#endif
#ifndef TEAMD_INSTALLED_LIBRARY_DIR
#define TEAMD_INSTALLED_LIBRARY_DIR "../share/teamd"
#endif

namespace teamd {
namespace {

namespace fs = std::filesystem;

// BINDIR/../share/teamd of the running executable, when it holds teamwork.asl.
std::string installed_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path dir = (exe.parent_path() / TEAMD_INSTALLED_LIBRARY_DIR).lexically_normal();
  return fs::is_regular_file(dir / "teamwork.asl", ec) ? dir.string() : std::string();
}

bool is_folder(const std::string& path) {
  std::error_code ec;
  return !path.empty() && fs::is_directory(path, ec);
}

}  // namespace

std::vector<std::string> library_paths() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("TEAMD_PATH")) {
    std::stringstream in(env);
    std::string item;
    while (std::getline(in, item, ':'))
      if (!item.empty()) paths.push_back(item);
  }
  if (std::string own = library_dir(); !own.empty()) paths.push_back(std::move(own));
  return paths;
}

std::string library_dir() {
  if (std::string installed = installed_dir(); !installed.empty()) return installed;
  return is_folder(TEAMD_LIBRARY_DIR) ? std::string(TEAMD_LIBRARY_DIR) : std::string();
}

std::string testing_dir() {
  if (const std::string installed = installed_dir(); !installed.empty()) {
    const std::string dir = installed + "/testing";
    if (is_folder(dir)) return dir;
  }
  return is_folder(TEAMD_TESTING_DIR) ? std::string(TEAMD_TESTING_DIR) : std::string();
}

}  // namespace teamd
