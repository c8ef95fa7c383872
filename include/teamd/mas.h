// Embedding teamd: a multi-agent system built in code or loaded from a .mas2j, with C++
// internal actions and environments, run on the calling thread until it ends.
#pragma once

#include <teamd/environment.h>
#include <teamd/expected.h>
#include <teamd/internal_actions.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace teamd {

class Runtime;

struct MasOptions {
  unsigned threads = 0;        // worker threads running agents; 0: one per core
  double speed = 1.0;          // mission time runs this many times faster than real time
  double max_time_s = 0;       // 0: no limit; else stop with status 124 after this real time
  bool exit_when_idle = true;  // end (status 0) when nothing can happen any more
  std::vector<std::string> library_paths;        // for include()
  std::function<void(std::string_view)> output;  // "[agent] text" lines; default: stdout
};

class Mas {
 public:
  explicit Mas(MasOptions options = {});
  ~Mas();
  Mas(const Mas&) = delete;
  Mas& operator=(const Mas&) = delete;

  // Registration, before load(), add_agent() and run().
  ActionRegistry& internal_actions();
  void register_environment(const std::string& name, EnvironmentFactory factory);
  void set_environment(std::unique_ptr<Environment> environment);

  // The project's agents (its `environment:` picks a registered one). Errors name
  // file:line:column, one a line.
  Expected<bool> load(const std::string& mas2j_path);
  // One agent from AgentSpeak text.
  Expected<bool> add_agent(const std::string& name, std::string_view source,
                           const std::string& file_name = "");

  // Percepts and timers from outside an environment (thread-safe).
  EnvironmentHost& host();
  // Runs until .stopMAS, stop(), idleness, max_time_s or a signal; returns the exit status.
  int run();
  void stop(int exit_code);

 private:
  std::vector<std::string> library_paths_;
  std::unique_ptr<Runtime> runtime_;
};

}  // namespace teamd
