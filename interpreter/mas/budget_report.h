// The per-agent budgets that dropped intentions unhandled during a run (issue 14): counted as
// they happen, on any agent's thread; at exit one stderr line per agent, and status 6.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "terms/atom.h"

namespace teamd {

// A run that would end 0 ends with this instead when a budget dropped an intention that no
// failure plan handled (docs/reliability.md, "Limits").
inline constexpr int budget_exit_status = 6;

class BudgetReport {
 public:
  void record(const std::string& agent, AtomId budget);
  bool empty() const;
  // "teamd: agent a: 3 intentions dropped by budgets (loop_limit 2, term_too_big 1)", one
  // line per agent in name order.
  std::vector<std::string> lines() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::map<std::string, std::size_t>> hits_;
};

}  // namespace teamd
