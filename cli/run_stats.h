// `teamd --stats`: what a user of a small board needs to know at exit: the peak heap (malloc's
// own statistics, sampled), the peak resident size, and how much the MAS did.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <thread>

namespace teamd {

class Runtime;

// Samples the heap in use (mallinfo2: in-use arena bytes plus mmapped blocks) every 5 ms on a
// thread of its own from construction to print(); costs nothing when not constructed.
class RunStats {
 public:
  RunStats();
  ~RunStats();
  RunStats(const RunStats&) = delete;
  RunStats& operator=(const RunStats&) = delete;

  // Stops sampling and prints one line: "teamd stats: peak heap 2.1 MiB, peak RSS 6.0 MiB,
  // 3 agents, 41250 reasoning cycles, 196 messages".
  void print(const Runtime& runtime, std::FILE* out);

  std::size_t peak_heap_bytes() const { return peak_heap_.load(); }

 private:
  void sample();
  void stop();

  std::atomic<std::size_t> peak_heap_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace teamd
