// Shared by the reliability tests: runs agents (from text, or a .mas2j project written to a
// temporary folder) on the real Runtime and collects what they print.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "mas/runtime.h"
#include "syntax/parse.h"

namespace teamd::reliability {

struct MasRun {
  int status = -1;
  std::vector<std::string> lines;

  std::string text() const {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
  }
  // Index of the first line containing `needle`, or -1.
  long find(std::string_view needle) const {
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].find(needle) != std::string::npos) return static_cast<long>(i);
    return -1;
  }
  bool has(std::string_view needle) const { return find(needle) >= 0; }
};

inline RuntimeOptions test_options(AgentSettings settings = {}, double max_time_s = 60) {
  RuntimeOptions o;
  o.threads = 2;
  o.max_time_s = max_time_s;
  o.agent_settings = settings;
  return o;
}

// Agents given as (name, source); each is loaded from its text as `<name>.asl`.
inline MasRun run_agents(const std::vector<std::pair<std::string, std::string>>& agents,
                         RuntimeOptions options = test_options()) {
  MasRun run;
  std::mutex mutex;
  options.output = [&](std::string_view line) {
    std::lock_guard lock(mutex);
    run.lines.emplace_back(line);
  };
  Runtime runtime(options);
  for (const auto& [name, source] : agents) {
    ParseOptions parse_options;
    parse_options.warn_singletons = false;
    auto parsed = parse_agent_text(source, name + ".asl", parse_options);
    std::string errors;
    for (const Diagnostic& d : parsed.diagnostics) errors += format_diagnostic(d) + "\n";
    EXPECT_TRUE(parsed.ok()) << errors;
    if (!parsed.ok()) return run;
    auto added = runtime.add_agent(name, *parsed.value, "file:" + name + ".asl");
    EXPECT_TRUE(added.ok()) << (added.ok() ? "" : added.error().message);
  }
  run.status = runtime.run();
  return run;
}

// A project folder under the test temp directory, removed when the test ends.
class ProjectDir {
 public:
  explicit ProjectDir(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() /
             ("teamd-reliability-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ProjectDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& file, const std::string& text) const {
    const auto path = dir_ / file;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// Loads and runs a .mas2j project.
inline MasRun run_project(const std::string& mas2j, RuntimeOptions options = test_options(),
                          std::string* load_error = nullptr) {
  MasRun run;
  std::mutex mutex;
  options.output = [&](std::string_view line) {
    std::lock_guard lock(mutex);
    run.lines.emplace_back(line);
  };
  auto project = parse_mas2j_file(mas2j);
  std::string errors;
  for (const Diagnostic& d : project.diagnostics) errors += format_diagnostic(d) + "\n";
  EXPECT_TRUE(project.ok()) << errors;
  if (!project.ok()) return run;
  Runtime runtime(options);
  auto loaded = runtime.load(*project.value);
  if (!loaded) {
    if (load_error) *load_error = loaded.error().message;
    return run;
  }
  run.status = runtime.run();
  return run;
}

}  // namespace teamd::reliability
