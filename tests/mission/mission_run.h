// Test helpers for the rescue mission end to end: three fake-nxt processes on loopback TCP,
// a .mas2j that binds agents/rescuer.asl and doctor.asl to them, the real teamd binary, and
// readers for what teamd prints (the summary, the per-robot command report) and for the
// fake NXTs' exit reports. Real processes, real sockets, real files.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../nxt_bridge/child_process.h"
#include "sanitizer_pace.h"

namespace teamd::mission_testing {

using teamd::nxt::testing::ChildProcess;

// Real-time budgets: the mission takes about 65 s of mission time, 3-5 s at --speed 20.
inline constexpr int kStartMs = 10000;
inline constexpr int kMissionMs = 90000;
inline constexpr double kSpeed = 20;
// The mission's --speed: kSpeed (divided by the slowdown of an emulator or a sanitizer:
// sanitizer_pace.h; the rescuer's robot world runs in simulation steps of mission time, the
// agents' reasoning in real time: a slow build at 20 lets the world run ahead of the agents,
// the search ending before the first discharge), or $TEAMD_SOAK_SPEED (scripts/soak --speed N).
// Faults and timeouts are in mission time, so a slower speed keeps the mission and multiplies only
// the real-time margins (link_grace 8 s is 400 ms of real time at 20, under a load of 20 about what
// a handshake between two starved processes takes).
inline std::string mission_speed() {
  const char* speed = std::getenv("TEAMD_SOAK_SPEED");
  return speed && *speed ? speed : teamd::testing::paced_speed_arg(kSpeed);
}

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// After a child exited, its last output may still be in the pipes: wait until the reader
// threads saw both pipes close (wait_for returns then, the text never being there).
inline void drain(ChildProcess& child) {
  child.wait_for(std::string("\x01end of output\x01"), 5000);
}

// A fresh directory under the build's temporary area, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            ("teamd-mission-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// The fake-nxt and teamd binaries: the build's, or $TEAMD_FAKE_NXT and $TEAMD_TEAMD
// (scripts/soak --fake-nxt: e.g. an AddressSanitizer build of fake-nxt under the harsh
// faults, issue 14's defect 4; both: a long soak of copies while the build changes).
inline std::string fake_nxt_binary() {
  const char* other = std::getenv("TEAMD_FAKE_NXT");
  return other && *other ? other : FAKE_NXT_BINARY;
}
inline std::string teamd_binary() {
  const char* other = std::getenv("TEAMD_TEAMD");
  return other && *other ? other : TEAMD_BINARY;
}

// One fake-nxt process: started on a port (0: any), its URL read from its first line.
class FakeRobot {
 public:
  FakeRobot(std::string role, std::string name, std::uint64_t seed, std::string profile = "teamd",
            std::string faults = "", int port = 0, std::string svg = "")
      : role_(std::move(role)),
        name_(std::move(name)),
        seed_(seed),
        profile_(std::move(profile)),
        faults_(std::move(faults)),
        svg_(std::move(svg)),
        port_(port) {}

  // Starts (or restarts after kill()) the process on the same port.
  bool start() {
    std::vector<std::string> argv = {fake_nxt_binary(),
                                     "--listen",
                                     "tcp://127.0.0.1:" + std::to_string(port_),
                                     "--robot",
                                     role_,
                                     "--name",
                                     name_,
                                     "--seed",
                                     std::to_string(seed_),
                                     "--speed",
                                     mission_speed(),
                                     "--profile",
                                     profile_};
    if (!faults_.empty()) argv.insert(argv.end(), {"--faults", faults_});
    if (!svg_.empty()) argv.insert(argv.end(), {"--svg", svg_});
    process_ = std::make_unique<ChildProcess>(argv);
    auto url = process_->line_after("listening on ", kStartMs);
    if (!url) return false;
    url_ = *url;
    port_ = std::stoi(url_.substr(url_.rfind(':') + 1));
    return true;
  }
  void kill() {
    process_->kill(SIGKILL);
    process_->wait_exit(5000);
  }
  // SIGTERM, then the report line it prints at exit ("" when none).
  std::string stop() {
    if (!process_) return "";
    process_->kill(SIGTERM);
    auto st = process_->wait_exit(10000);
    exit_status_ = st ? *st : -1;
    drain(*process_);
    for (const auto& l : split_lines(process_->out()))
      if (l.find(" report: ") != std::string::npos) report_ = l;
    return report_;
  }
  const std::string& url() const { return url_; }
  const std::string& name() const { return name_; }
  const std::string& report() const { return report_; }
  int exit_status() const { return exit_status_; }
  ChildProcess& process() { return *process_; }

 private:
  std::string role_, name_;
  std::uint64_t seed_;
  std::string profile_, faults_, svg_;
  int port_;
  std::string url_, report_;
  int exit_status_ = -1;
  std::unique_ptr<ChildProcess> process_;
};

// Key=value pairs of a fake-nxt report line.
inline std::map<std::string, std::string> report_fields(const std::string& line) {
  std::map<std::string, std::string> out;
  std::istringstream in(line);
  for (std::string word; in >> word;) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) out[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return out;
}

// teamd's per-robot line at exit: "nxt NAME: C commands: D done, F failed, U unfinished; ...".
struct CommandReport {
  int commands = -1, done = -1, failed = -1, unfinished = -1, connections = -1, link_losses = -1,
      bad_inputs = -1;
};
inline std::optional<CommandReport> command_report(const std::string& err,
                                                   const std::string& robot) {
  const std::regex re(
      "nxt " + robot +
      ": ([0-9]+) commands: ([0-9]+) done, ([0-9]+) failed, ([0-9]+) unfinished; ([0-9]+) "
      "connections, ([0-9]+) link losses, ([0-9]+) bad inputs");
  std::smatch m;
  if (!std::regex_search(err, m, re)) return std::nullopt;
  return CommandReport{std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]),
                       std::stoi(m[5]), std::stoi(m[6]), std::stoi(m[7])};
}

// The three robots of the 2012 lab as fake-nxt processes.
struct Lab {
  explicit Lab(std::uint64_t seed, const std::string& profile = "teamd",
               const std::string& faults = "", const std::string& rescuer_svg = "")
      : rescuer("rescuer", "Rescuer", seed, profile, faults, 0, rescuer_svg),
        doctor1("doctor", "Doctor1", seed + 1, profile, faults),
        doctor2("doctor", "Doctor2", seed + 2, profile, faults) {}
  bool start() { return rescuer.start() && doctor1.start() && doctor2.start(); }
  void stop() {
    rescuer.stop();
    doctor1.stop();
    doctor2.stop();
  }
  FakeRobot& robot_of(const std::string& agent) {
    return agent == "rescuer" ? rescuer : agent == "doctor1" ? doctor1 : doctor2;
  }
  FakeRobot rescuer, doctor1, doctor2;
};

// A .mas2j binding the mission's agents (from the source tree) to the lab's TCP robots.
inline std::string write_project(const TempDir& dir, Lab& lab,
                                 const std::string& profile = "teamd") {
  const std::string agents = std::string(TEAMD_SOURCE_DIR) + "/agents/";
  const std::string path = dir.file("rescue_tcp.mas2j");
  std::ofstream out(path);
  const auto agent = [&](const char* name, const char* file, FakeRobot& robot, const char* role) {
    out << "        " << name << " " << agents << file << " [nxt=\"" << robot.url()
        << "\", nxt_name=\"" << robot.name() << "\", nxt_profile=\"" << profile << "\", nxt_role=\""
        << role << "\"];\n";
  };
  out << "// Written by tests/mission: the rescue agents on three fake-nxt processes.\n"
      << "MAS rescue_tcp {\n    agents:\n";
  agent("rescuer", "rescuer.asl", lab.rescuer, "rescuer");
  agent("doctor1", "doctor.asl", lab.doctor1, "doctor");
  agent("doctor2", "doctor.asl", lab.doctor2, "doctor");
  out << "}\n";
  return path;
}

inline std::unique_ptr<ChildProcess> start_teamd(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {teamd_binary(),  "--threads",  "1",  "--speed",
                                   mission_speed(), "--max-time", "120"};
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<ChildProcess>(argv);
}

// What the rescuer printed, read back: the summary, per patient who attended, preemptions.
struct Mission {
  int status = -1;
  std::string out, err;
  std::vector<std::string> lines;

  bool has(const std::string& text) const { return out.find(text) != std::string::npos; }
  int line(const std::string& text, int from = 0) const {
    for (std::size_t i = static_cast<std::size_t>(from); i < lines.size(); ++i)
      if (lines[i].find(text) != std::string::npos) return static_cast<int>(i);
    return -1;
  }
  int count(const std::string& text) const {
    int n = 0;
    for (const auto& l : lines) n += l.find(text) != std::string::npos ? 1 : 0;
    return n;
  }
  // "RESCUE SUMMARY: F found, A attended, D discharged" -> {F, A, D}.
  std::optional<std::array<int, 3>> summary() const {
    std::smatch m;
    static const std::regex re(
        "RESCUE SUMMARY: ([0-9]+) found, ([0-9]+) attended, ([0-9]+) discharged");
    if (!std::regex_search(out, m, re)) return std::nullopt;
    return std::array<int, 3>{std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3])};
  }
  // From the summary: injured K -> the doctor that attended them ("nobody" when none).
  std::map<int, std::string> attended_by() const {
    std::map<int, std::string> out_map;
    static const std::regex re(R"(\[rescuer\] injured ([0-9]+) \(.*attended by ([a-z0-9]+) until)");
    for (const auto& l : lines) {
      std::smatch m;
      if (std::regex_search(l, m, re)) out_map[std::stoi(m[1])] = m[2];
    }
    return out_map;
  }
};

inline Mission finish(ChildProcess& teamd, int limit_ms = kMissionMs) {
  Mission m;
  auto st = teamd.wait_exit(limit_ms);
  m.status = st ? *st : -1;
  drain(teamd);
  m.out = teamd.out();
  m.err = teamd.err();
  m.lines = split_lines(m.out);
  if (std::getenv("TEAMD_TEST_VERBOSE")) std::fprintf(stderr, "%s%s", m.out.c_str(), m.err.c_str());
  return m;
}

inline std::string severity_of(const std::string& colour) {
  return colour == "red" ? "3" : colour == "navy" ? "2" : "1";
}

}  // namespace teamd::mission_testing
