// Polls every 50 ms: the elapsed time while loading, the resident size always.
#include "cli/watchdog.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "mas/runtime.h"

namespace teamd {
namespace {

std::size_t resident_mib() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) >> 20;
}

}  // namespace

std::size_t default_max_memory_mib() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  const std::size_t total =
      pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) >> 20
                            : 0;
  const std::size_t three_quarters = total / 4 * 3;
  return three_quarters > 0 && three_quarters < 8192 ? three_quarters : 8192;
}

Watchdog::Watchdog(double max_time_s, std::size_t max_memory_mib)
    : max_time_s_(max_time_s), max_memory_mib_(max_memory_mib), thread_([this] { loop(); }) {}

Watchdog::~Watchdog() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Watchdog::running(Runtime& runtime) { runtime_ = &runtime; }

void Watchdog::loop() {
  const auto start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point stopped_at{};
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(50), [this] { return quit_; })) {
    Runtime* runtime = runtime_.load();
    const auto now = std::chrono::steady_clock::now();
    if (!runtime && max_time_s_ > 0 && now - start > std::chrono::duration<double>(max_time_s_)) {
      std::fprintf(stderr,
                   "teamd: --max-time of %g s reached while loading the project, stopping\n",
                   max_time_s_);
      std::fflush(stdout);
      std::_Exit(124);
    }
    if (max_memory_mib_ == 0) continue;
    const std::size_t resident = resident_mib();
    if (resident <= max_memory_mib_) continue;
    if (!runtime) {
      std::fprintf(stderr,
                   "teamd: memory budget of %zu MiB exceeded while loading (resident %zu MiB), "
                   "stopping (--max-memory)\n",
                   max_memory_mib_, resident);
      std::fflush(stdout);
      std::_Exit(memory_exit_status);
    }
    if (stopped_at == std::chrono::steady_clock::time_point{}) {
      std::fprintf(stderr,
                   "teamd: memory budget of %zu MiB exceeded (resident %zu MiB), stopping the MAS "
                   "(--max-memory)\n",
                   max_memory_mib_, resident);
      stopped_at = now;
      runtime->stop(memory_exit_status);
    } else if (now - stopped_at > std::chrono::seconds(3)) {
      std::fprintf(stderr, "teamd: still over the memory budget 3 s after stopping; exiting\n");
      std::fflush(stdout);
      std::_Exit(memory_exit_status);
    }
  }
}

}  // namespace teamd
