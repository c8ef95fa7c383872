// The heap is sampled rather than counted: counting every operator new would put a shared
// atomic on the message path of every run; a 5 ms sampler costs nothing there and misses
// only spikes shorter than that.
#include "cli/run_stats.h"

#include <malloc.h>
#include <sys/resource.h>

#include <chrono>

#include "mas/runtime.h"

namespace teamd {

RunStats::RunStats()
    : thread_([this] {
        std::unique_lock lock(mutex_);
        do sample();
        while (!wake_.wait_for(lock, std::chrono::milliseconds(5), [this] { return quit_; }));
      }) {}

RunStats::~RunStats() { stop(); }

void RunStats::sample() {
  const struct mallinfo2 info = ::mallinfo2();
  const std::size_t in_use = info.uordblks + info.hblkhd;
  std::size_t peak = peak_heap_.load();
  while (in_use > peak && !peak_heap_.compare_exchange_weak(peak, in_use)) {
  }
}

void RunStats::stop() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RunStats::print(const Runtime& runtime, std::FILE* out) {
  stop();
  sample();
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  const double mib = 1024.0 * 1024.0;
  const Runtime::Totals totals = runtime.totals();
  std::fprintf(
      out,
      "teamd stats: peak heap %.1f MiB, peak RSS %.1f MiB, %zu agents, %llu reasoning cycles, "
      "%llu messages",
      static_cast<double>(peak_heap_.load()) / mib,
      static_cast<double>(usage.ru_maxrss) * 1024.0 / mib, totals.agents,
      static_cast<unsigned long long>(totals.cycles),
      static_cast<unsigned long long>(totals.messages));
  for (const auto& [name, value] : totals.environment)
    std::fprintf(out, ", %llu %s", static_cast<unsigned long long>(value), name.c_str());
  std::fputc('\n', out);
}

}  // namespace teamd
