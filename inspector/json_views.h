// The inspector's JSON (nlohmann-json): the MAS, a mind in sections (for deltas), plans,
// history and robots, from the snapshot values of teamd/inspection.h and robot_status.h.
#pragma once

#include <teamd/inspection.h>
#include <teamd/robot_status.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace teamd::inspector {

nlohmann::json mas_json(const inspect::MasSnapshot& mas);
// A mind's sections, each serialised once: a client is sent those that changed since the
// last mind it was sent (a delta), all of them the first time.
using MindSections = std::map<std::string, std::string>;  // name -> JSON text
MindSections mind_sections(const inspect::MindSnapshot& mind);
nlohmann::json mind_json(const inspect::MindSnapshot& mind);  // whole (history, /api/mind)
nlohmann::json plans_json(const inspect::MindSnapshot& mind);
nlohmann::json robots_json(const std::vector<nxt::RobotStatus>& robots);

}  // namespace teamd::inspector
