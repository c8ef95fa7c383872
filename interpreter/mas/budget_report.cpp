// BudgetReport: a map under a mutex (budget hits are rare; agents of any thread record).
#include "mas/budget_report.h"

namespace teamd {

void BudgetReport::record(const std::string& agent, AtomId budget) {
  std::lock_guard lock(mutex_);
  ++hits_[agent][std::string(atom_name(budget))];
}

bool BudgetReport::empty() const {
  std::lock_guard lock(mutex_);
  return hits_.empty();
}

std::vector<std::string> BudgetReport::lines() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [agent, budgets] : hits_) {
    std::size_t total = 0;
    std::string which;
    for (const auto& [budget, n] : budgets) {
      total += n;
      which += (which.empty() ? "" : ", ") + budget + " " + std::to_string(n);
    }
    out.push_back("teamd: agent " + agent + ": " + std::to_string(total) +
                  (total == 1 ? " intention" : " intentions") +
                  " dropped by a budget, no failure plan (" + which + ")");
  }
  return out;
}

}  // namespace teamd
