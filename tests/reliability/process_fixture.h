// Shared by the reliability tests that run the real teamd binary against robots over
// loopback TCP: fake-nxt processes, a scratch copy of the rescue mission, describe().
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../nxt_bridge/child_process.h"

#ifndef FAKE_NXT_BINARY
#define FAKE_NXT_BINARY ""
#endif

namespace teamd::reliability {

using nxt::testing::ChildProcess;

inline std::string describe(const ChildProcess& p, const std::string& what = "teamd") {
  return "--- " + what + " stdout ---\n" + p.out() + "\n--- " + what + " stderr ---\n" + p.err();
}

// Returns once the process's stdout and stderr are closed (it exited): out() and err() are final.
inline void wait_for_end_of_output(ChildProcess& p) { p.wait_for(std::string(1, '\0'), 5000); }

inline std::vector<std::string> teamd_args(std::vector<std::string> args) {
  args.insert(args.begin(), TEAMD_BINARY);
  return args;
}

// A `fake-nxt` process on an ephemeral loopback port, logging at debug level (it logs
// "link dropped: end of stream from the PC" when teamd closes the LeJOS way).
struct FakeNxtProcess {
  FakeNxtProcess(const std::string& role, const std::string& name, const std::string& speed)
      : child({FAKE_NXT_BINARY, "--listen", "tcp://127.0.0.1:0", "--robot", role, "--name", name,
               "--profile", "teamd", "--speed", speed, "--seed", "5", "--verbose"}) {
    if (auto line = child.line_after("listening on ", 10000)) url = *line;
  }
  ChildProcess child;
  std::string url;
};

// A scratch copy of agents/ (the rescue mission) whose rescue.mas2j binds each robot to
// the given tcp:// URL instead of its Bluetooth address. Removed when the test ends.
class MissionDir {
 public:
  MissionDir() {
    namespace fs = std::filesystem;
    static std::atomic<int> n{0};
    dir_ = fs::temp_directory_path() /
           ("teamd-mission-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    fs::create_directories(dir_);
    for (const auto& e : fs::directory_iterator(fs::path(TEAMD_SOURCE_DIR) / "agents"))
      if (e.path().extension() == ".asl") fs::copy_file(e.path(), dir_ / e.path().filename());
  }
  ~MissionDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  MissionDir(const MissionDir&) = delete;
  MissionDir& operator=(const MissionDir&) = delete;

  // rescue.mas2j with bt://ADDR replaced by the URLs, in the order rescuer, doctor1, doctor2.
  std::string rescue_over_tcp(const std::string& rescuer, const std::string& doctor1,
                              const std::string& doctor2) {
    std::ifstream in(std::filesystem::path(TEAMD_SOURCE_DIR) / "agents" / "rescue.mas2j");
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    for (const auto& [from, to] :
         std::vector<std::pair<std::string, std::string>>{{"bt://00:16:53:12:AD:91", rescuer},
                                                          {"bt://00:16:53:0F:95:41", doctor1},
                                                          {"bt://00:16:53:11:13:F7", doctor2}}) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from << " is no longer in agents/rescue.mas2j";
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return write("rescue.mas2j", text);
  }
  std::string write(const std::string& file, const std::string& text) const {
    const auto path = dir_ / file;
    std::ofstream(path) << text;
    return path.string();
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace teamd::reliability
