// Team view from beliefs: the initiator's view of a task first (it grants the claims and
// repairs the team), the other members' where it has none.
#include "team_view.h"

#include <algorithm>

namespace teamd::inspector {

using nlohmann::json;

std::vector<std::string> split_list_text(const std::string& text) {
  std::vector<std::string> out;
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') return out;
  int depth = 0;
  bool quoted = false;
  std::string item;
  for (std::size_t i = 1; i + 1 < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' && (i == 0 || text[i - 1] != '\\')) quoted = !quoted;
    if (!quoted) {
      if (c == '(' || c == '[' || c == '{') ++depth;
      if (c == ')' || c == ']' || c == '}') --depth;
      if (c == ',' && depth == 0) {
        out.push_back(item);
        item.clear();
        continue;
      }
    }
    item += c;
  }
  if (!item.empty()) out.push_back(item);
  return out;
}

namespace {

struct TaskState {
  std::string plan, initiator, status;
  std::vector<std::string> team, actions, impossible;
  std::map<std::pair<std::string, std::string>, std::string> outcomes;  // (action, item) -> value
  std::map<std::pair<std::string, std::string>, std::string> claims;    // (action, item) -> holder
  std::set<std::pair<std::string, std::string>> exhausted;              // (action, member)
  std::vector<std::pair<std::string, std::string>> lost;                // (agent, why)
  std::set<std::string> members_seen;  // the agents whose minds know the task
};

const std::vector<std::string>* team_args(const inspect::BeliefView& b, const char* key) {
  return b.key == key ? &b.args : nullptr;
}

}  // namespace

void TeamTracker::note(double ms, const std::string& task, const std::string& kind,
                       const std::string& text) {
  timeline_.push_back({{"ms", ms}, {"task", task}, {"kind", kind}, {"text", text}});
  if (timeline_.size() > max_timeline) timeline_.erase(timeline_.begin());
}

json TeamTracker::update(const std::vector<inspect::MindSnapshot>& minds, double mission_ms) {
  std::map<std::string, TaskState> tasks;
  std::map<std::string, std::vector<std::string>> plans;  // plan(P, As), from any agent
  // Pass 1: who initiates what.
  for (const auto& mind : minds)
    for (const auto& b : mind.beliefs)
      if (auto* a = team_args(b, "initiator/2")) tasks[(*a)[0]].initiator = (*a)[1];
  for (const auto& mind : minds) {
    for (const auto& b : mind.beliefs) {
      const auto& a = b.args;
      if (b.key == "plan/2") plans[a[0]] = split_list_text(a[1]);
      if (b.key == "team/3") {
        TaskState& t = tasks[a[0]];
        t.members_seen.insert(mind.agent);
        if (t.team.empty() || mind.agent == t.initiator) {
          t.plan = a[1];
          t.team = split_list_text(a[2]);
        }
      }
    }
  }
  for (const auto& mind : minds) {
    for (const auto& b : mind.beliefs) {
      const auto& a = b.args;
      auto it = a.empty() ? tasks.end() : tasks.find(a[0]);
      if (it == tasks.end()) continue;
      TaskState& t = it->second;
      const bool from_initiator = mind.agent == t.initiator;
      if (b.key == "outcome/4") t.outcomes[{a[1], a[2]}] = a[3];
      if (b.key == "claimed/4" && (from_initiator || !t.claims.count({a[1], a[2]})))
        t.claims[{a[1], a[2]}] = a[3];
      if (b.key == "exhausted/3") t.exhausted.insert({a[1], a[2]});
      if (b.key == "task_status/2" && (from_initiator || t.status.empty())) t.status = a[1];
      if (b.key == "lost/3" && from_initiator) t.lost.push_back({a[1], a[2]});
      if (b.key == "impossible_reason/2") t.impossible.push_back(a[1]);
    }
  }
  json out = json::array();
  for (auto& [name, t] : tasks) {
    if (t.team.empty() && t.status.empty()) continue;
    if (auto p = plans.find(t.plan); p != plans.end()) t.actions = p->second;
    // Members as the library holds them, [Agent, Provides], shown "agent (provides)".
    for (std::string& m : t.team)
      if (auto parts = split_list_text(m); parts.size() == 2) m = parts[0] + " " + parts[1];
    std::string team_text;
    for (const auto& m : t.team) team_text += (team_text.empty() ? "" : ", ") + m;
    if (last_team_[name] != team_text) {
      note(mission_ms, name, last_team_[name].empty() ? "formed" : "repaired", "team " + team_text);
      last_team_[name] = team_text;
    }
    if (!t.status.empty() && last_status_[name] != t.status) {
      note(mission_ms, name, "status", "task " + t.status);
      last_status_[name] = t.status;
    }
    json lost = json::array();
    for (const auto& [agent, why] : t.lost) {
      lost.push_back({{"agent", agent}, {"why", why}});
      if (seen_lost_.insert(name + "\n" + agent + "\n" + why).second)
        note(mission_ms, name, "lost", agent + " lost: " + why);
    }
    json outcomes = json::array(), claims = json::array(), exhausted = json::array();
    std::vector<std::string> items;
    for (const auto& [key, value] : t.outcomes) {
      outcomes.push_back({{"action", key.first}, {"item", key.second}, {"value", value}});
      if (std::find(items.begin(), items.end(), key.second) == items.end())
        items.push_back(key.second);
    }
    for (const auto& [key, holder] : t.claims)
      claims.push_back({{"action", key.first}, {"item", key.second}, {"holder", holder}});
    for (const auto& [action, member] : t.exhausted)
      exhausted.push_back({{"action", action}, {"member", member}});
    out.push_back({{"task", name},
                   {"plan", t.plan},
                   {"actions", t.actions},
                   {"initiator", t.initiator},
                   {"team", t.team},
                   {"status", t.status},
                   {"items", items},
                   {"outcomes", std::move(outcomes)},
                   {"claims", std::move(claims)},
                   {"exhausted", std::move(exhausted)},
                   {"lost", std::move(lost)},
                   {"impossible", t.impossible}});
  }
  return {{"type", "team"},
          {"mission_ms", mission_ms},
          {"tasks", std::move(out)},
          {"timeline", timeline_}};
}

}  // namespace teamd::inspector
