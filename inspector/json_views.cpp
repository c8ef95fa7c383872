// Snapshots to JSON for the page and the HTTP API (docs/inspector.md lists the fields).
#include "json_views.h"

namespace teamd::inspector {

using nlohmann::json;

json mas_json(const inspect::MasSnapshot& mas) {
  json agents = json::array();
  for (const auto& a : mas.agents)
    agents.push_back({{"name", a.name},
                      {"state", a.state},
                      {"cycles", a.cycles},
                      {"events", a.events},
                      {"intentions", a.intentions},
                      {"mailbox", a.mailbox},
                      {"messages_in", a.messages_in},
                      {"messages_out", a.messages_out},
                      {"paused", a.paused}});
  return {{"type", "mas"},
          {"mission_ms", mas.mission_ms},
          {"paused", mas.paused},
          {"stopping", mas.stopping},
          {"agents", std::move(agents)}};
}

namespace {

json beliefs_json(const inspect::MindSnapshot& mind) {
  json out = json::array();
  for (const auto& b : mind.beliefs)
    out.push_back({{"key", b.key},
                   {"text", b.text},
                   {"args", b.args},
                   {"sources", b.sources},
                   {"rule", b.rule}});
  return out;
}

json events_json(const inspect::MindSnapshot& mind) {
  json out = json::array();
  for (const auto& e : mind.events)
    out.push_back({{"trigger", e.trigger}, {"internal", e.internal}, {"intention", e.intention}});
  return out;
}

json intentions_json(const inspect::MindSnapshot& mind) {
  json out = json::array();
  for (const auto& i : mind.intentions) {
    json stack = json::array();
    for (const auto& m : i.stack)
      stack.push_back({{"label", m.label},
                       {"trigger", m.trigger},
                       {"step", m.step},
                       {"file", m.file},
                       {"line", m.line},
                       {"plan_file", m.plan_file},
                       {"plan_line", m.plan_line},
                       {"plan", m.plan_text},
                       {"bindings", m.bindings}});
    out.push_back({{"id", i.id}, {"state", i.state}, {"stack", std::move(stack)}});
  }
  return out;
}

}  // namespace

MindSections mind_sections(const inspect::MindSnapshot& mind) {
  MindSections s;
  s["beliefs"] = beliefs_json(mind).dump();
  s["events"] = events_json(mind).dump();
  s["intentions"] = intentions_json(mind).dump();
  s["mailbox"] = std::to_string(mind.mailbox);
  s["cycle"] = std::to_string(mind.cycle);
  return s;
}

json mind_json(const inspect::MindSnapshot& mind) {
  return {{"agent", mind.agent},
          {"cycle", mind.cycle},
          {"mission_ms", mind.mission_ms},
          {"mailbox", mind.mailbox},
          {"beliefs", beliefs_json(mind)},
          {"events", events_json(mind)},
          {"intentions", intentions_json(mind)}};
}

json plans_json(const inspect::MindSnapshot& mind) {
  json plans = json::array();
  for (const auto& p : mind.plans)
    plans.push_back({{"label", p.label}, {"text", p.text}, {"file", p.file}, {"line", p.line}});
  return {{"type", "plans"}, {"agent", mind.agent}, {"plans", std::move(plans)}};
}

namespace {

json point_json(const nxt::RobotPoint& p) {
  return {{"x", p.x}, {"y", p.y}, {"heading", p.heading}};
}

json track_json(const std::vector<nxt::RobotPoint>& track) {
  json out = json::array();
  for (const auto& p : track) out.push_back({p.x, p.y});
  return out;
}

json sheets_json(const std::vector<nxt::RobotSheet>& sheets) {
  json out = json::array();
  for (const auto& s : sheets)
    out.push_back({{"key", s.key},
                   {"x", s.x},
                   {"y", s.y},
                   {"w", s.w},
                   {"h", s.h},
                   {"colour", s.colour},
                   {"removed", s.removed}});
  return out;
}

}  // namespace

json robots_json(const std::vector<nxt::RobotStatus>& robots) {
  json out = json::array();
  for (const auto& r : robots) {
    json j = {{"agent", r.agent},
              {"name", r.name},
              {"url", r.url},
              {"profile", r.profile},
              {"role", r.role},
              {"link", r.link},
              {"commands", r.commands},
              {"commands_done", r.commands_done},
              {"commands_failed", r.commands_failed},
              {"sent", r.sent},
              {"acked", r.acked},
              {"resent", r.resent},
              {"outstanding", r.outstanding},
              {"connects", r.connects},
              {"disconnects", r.disconnects},
              {"heartbeat_rtt_ms", r.heartbeat_rtt_ms},
              {"track", track_json(r.track)},
              {"found", sheets_json(r.found)}};
    j["pose"] = r.pose ? point_json(*r.pose) : json();
    if (r.fake) {
      json obstacles = json::array();
      for (const auto& b : r.fake->obstacles) obstacles.push_back({b.x0, b.y0, b.x1, b.y1});
      j["fake"] = {{"width", r.fake->width},
                   {"height", r.fake->height},
                   {"truth", point_json(r.fake->truth)},
                   {"track", track_json(r.fake->track)},
                   {"sheets", sheets_json(r.fake->sheets)},
                   {"obstacles", std::move(obstacles)}};
    }
    out.push_back(std::move(j));
  }
  return {{"type", "robots"}, {"robots", std::move(out)}};
}

}  // namespace teamd::inspector
