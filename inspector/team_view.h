// The team view: each task's plan, team, claims, outcomes and losses, derived from the
// teamwork library's beliefs (docs/teamwork.md) in every agent's mind, with a timeline of
// formations, repairs, losses and ends as the inspector saw them happen.
#pragma once

#include <teamd/inspection.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace teamd::inspector {

// "[a,b(1,2),c]" -> {"a", "b(1,2)", "c"} (a term's text, split at its top-level commas).
std::vector<std::string> split_list_text(const std::string& text);

class TeamTracker {
 public:
  static constexpr std::size_t max_timeline = 500;
  // The minds of all agents (beliefs suffice): the team view's JSON ({"type": "team"}).
  nlohmann::json update(const std::vector<inspect::MindSnapshot>& minds, double mission_ms);

 private:
  void note(double ms, const std::string& task, const std::string& kind, const std::string& text);
  std::map<std::string, std::string> last_team_, last_status_;
  std::set<std::string> seen_lost_;
  std::vector<nlohmann::json> timeline_;
};

}  // namespace teamd::inspector
