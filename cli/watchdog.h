// The command's watchdog thread: --max-time while the project loads (parsing and creating
// agents run before the runtime's own timer), and the memory budget (--max-memory, the
// process's resident size) for the whole run. Over a budget while loading, teamd exits at
// once; while running, the MAS is stopped the orderly way (robots halted, links closed).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>

namespace teamd {

class Runtime;

// Default memory budget: three quarters of the machine's memory, at most 8 GiB.
std::size_t default_max_memory_mib();

class Watchdog {
 public:
  Watchdog(double max_time_s, std::size_t max_memory_mib);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Loading is over: the runtime's timer takes --max-time over; memory stops `runtime`.
  void running(Runtime& runtime);

  static constexpr int memory_exit_status = 4;

 private:
  void loop();

  const double max_time_s_;
  const std::size_t max_memory_mib_;
  std::atomic<Runtime*> runtime_{nullptr};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace teamd
