// Small measurements the reliability tests share: elapsed wall time and a process's
// resident memory (from /proc). Header-only; test code only.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <fstream>
#include <string>

namespace teamd::reliability {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// VmRSS of process `pid` in KiB (0 when it is gone).
inline long resident_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    in.ignore(1 << 10, '\n');
  }
  return 0;
}

}  // namespace teamd::reliability
