// Test fixture for agent and runtime tests: parses real AgentSpeak with parse_agent_text,
// runs it in a real Runtime (one thread, output captured) and returns the printed lines
// and the exit status; the Runtime stays alive for inspecting beliefs afterwards.
// Also: running the real `teamd` binary on a temporary project. Header-only.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mas/runtime.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

// Tests that measure memory skip themselves under AddressSanitizer (its quarantine keeps
// freed memory resident): TEAMD_UNDER_ASAN.
#include "sanitizer_pace.h"

namespace teamd::testing {

// Resident memory of this process in bytes (Linux), or 0 when it cannot be read.
inline double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

struct AgentSource {
  std::string name;
  std::string text;
};

struct RunOptions {
  RuntimeOptions runtime;
  // Called after the agents are added and before run(): register internal actions,
  // environments.
  std::function<void(Runtime&)> setup;
  RunOptions() {
    runtime.threads = 1;
    runtime.max_time_s = 10;  // a hung test fails with 124 instead of hanging the suite
  }
};

struct RunResult {
  std::unique_ptr<Runtime> runtime;
  std::shared_ptr<std::vector<std::string>> captured;
  int exit_code = -1;
  bool loaded = false;

  const std::vector<std::string>& lines() const { return *captured; }
  // The lines printed by one agent, without the "[agent] " prefix.
  std::vector<std::string> lines_of(const std::string& agent) const {
    std::vector<std::string> out;
    const std::string prefix = "[" + agent + "] ";
    for (const std::string& l : *captured)
      if (l.rfind(prefix, 0) == 0) out.push_back(l.substr(prefix.size()));
    return out;
  }
  bool printed(const std::string& line) const {
    return std::find(captured->begin(), captured->end(), line) != captured->end();
  }
  // True when some captured line contains `text`.
  bool printed_containing(const std::string& text) const {
    return std::any_of(captured->begin(), captured->end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  }
  // The agent's beliefs as printed (with annotations), in belief-base order.
  std::vector<std::string> beliefs(const std::string& agent) const {
    std::vector<std::string> out;
    Agent* a = runtime->find_agent(agent);
    if (!a) return out;
    for (const BeliefPtr& b : a->beliefs().all())
      if (!b->is_rule()) out.push_back(to_string(b->literal));
    return out;
  }
  bool believes(const std::string& agent, const std::string& literal) const {
    auto all = beliefs(agent);
    return std::find(all.begin(), all.end(), literal) != all.end();
  }
  std::string output() const {
    std::string out;
    for (const std::string& l : *captured) out += l + "\n";
    return out;
  }
};

// Runs several agents (created in the given order) until they are idle, stop or time out.
inline RunResult run_agents(const std::vector<AgentSource>& agents, RunOptions options = {}) {
  RunResult result;
  result.captured = std::make_shared<std::vector<std::string>>();
  auto captured = result.captured;
  options.runtime.output = [captured](std::string_view line) { captured->emplace_back(line); };
  result.runtime = std::make_unique<Runtime>(options.runtime);
  for (const AgentSource& source : agents) {
    ParseOptions parse_options;
    parse_options.warn_singletons = false;
    auto program = parse_agent_text(source.text, source.name + ".asl", parse_options);
    if (!program.ok()) {
      for (const Diagnostic& d : program.diagnostics) ADD_FAILURE() << format_diagnostic(d);
      return result;
    }
    auto added =
        result.runtime->add_agent(source.name, *program.value, "file:" + source.name + ".asl");
    if (!added) {
      ADD_FAILURE() << added.error().message;
      return result;
    }
  }
  result.loaded = true;
  if (options.setup) options.setup(*result.runtime);
  result.exit_code = result.runtime->run();
  return result;
}

// Runs one agent named `ag`.
inline RunResult run_program(const std::string& asl, RunOptions options = {}) {
  return run_agents({AgentSource{"ag", asl}}, std::move(options));
}

// ---- the real binary ----

// A temporary directory, removed with its contents at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "teamd-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data()) ? pattern : std::string();
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

struct ProcessResult {
  int exit_code = -1;  // the status, or 128 + signal when killed by one
  std::string out;
  std::string err;
  double seconds = 0;
};

// Runs the teamd binary with `args`; if `kill_after_ms` >= 0, sends `signal_number` to it
// after that many milliseconds. Never waits longer than `limit_ms` (then kills it). `cwd`:
// the folder it runs in (the test's own when empty).
inline ProcessResult run_teamd(const std::vector<std::string>& args, int kill_after_ms = -1,
                               int signal_number = SIGTERM, int limit_ms = 20000,
                               const std::string& cwd = "") {
  ProcessResult result;
  TempDir io;
  const std::string out_path = (io.path() / "out").string();
  const std::string err_path = (io.path() / "err").string();
  const auto start = std::chrono::steady_clock::now();
  // Everything the child needs is prepared before fork(): it only calls async-signal-safe
  // functions.
  std::string binary = TEAMD_BINARY;
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  argv.push_back(binary.data());
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t pid = fork();
  if (pid == 0) {
    if (dup2(out_fd, 1) < 0 || dup2(err_fd, 2) < 0) _exit(126);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(125);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out_fd);
  close(err_fd);
  bool signalled = false;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(
                             std::chrono::steady_clock::now() - start)
                             .count();
    if (kill_after_ms >= 0 && !signalled && elapsed >= kill_after_ms) {
      kill(pid, signal_number);
      signalled = true;
    }
    if (elapsed > limit_ms) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "teamd did not end within " << limit_ms << " ms";
      break;
    }
    usleep(5000);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.exit_code = 128 + WTERMSIG(status);
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  return result;
}

}  // namespace teamd::testing
