// Jason 3.3's agent options (jason.runtime.Settings) and teamd's own, with what teamd does
// with each: honoured, or a warning that says how teamd runs instead.
#include "syntax/mas2j_options.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "terms/term_print.h"

namespace teamd::syntax {
namespace {

std::string text_of(const Term& v) {
  if (v.is_string()) return std::string(v.string_value());
  if (v.is_atom()) return std::string(atom_name(v.atom_id()));
  return to_string(v);
}

// teamd's own options, read by the runtime (interpreter/mas/runtime.cpp), and the NXT
// bridge's, all named nxt or nxt_* (nxt_bridge/environment/robot_binding.cpp checks those).
bool teamd_option(std::string_view key) {
  static constexpr std::array<std::string_view, 13> keys{
      "plans_from",     "trusted_plan_sources", "max_loop_iterations", "max_mailbox",
      "max_events",     "max_message_bytes",    "max_intention_depth", "max_query_steps",
      "max_query_size", "max_intentions",       "max_string_bytes",    "max_list_length",
      "max_term_size"};
  if (key == "nxt" || key.starts_with("nxt_")) return true;
  for (std::string_view k : keys)
    if (k == key) return true;
  return false;
}

}  // namespace

std::string agent_option_warning(const std::string& key, const Term& value) {
  const std::string v = text_of(value);
  const std::string given = "option " + key + "=" + v;
  if (key == "beliefs" || key == "goals" || teamd_option(key)) return "";
  if (key == "tro") {
    if (v == "true" || v == "false") return "";
    return given +
           ": tro is true or false; taken as false (tail-recursion optimisation off), "
           "as Jason does";
  }
  if (key == "events") {
    if (v == "discard") return "";
    return given +
           " is not honoured: teamd discards external events without an applicable plan "
           "(events=discard)";
  }
  if (key == "intBels") {
    if (v == "sameFocus") return "";
    return given +
           " is not honoured: teamd handles a plan's belief changes in the same "
           "intention (intBels=sameFocus)";
  }
  if (key == "nrcbp") {
    if (v == "1") return "";
    return given +
           " is not honoured: teamd agents take percepts as they come, every cycle "
           "(nrcbp=1)";
  }
  if (key == "verbose") {
    if (v == "1" || v == "0") return "";
    return given +
           " is not honoured: teamd prints as Jason's verbose=1 (Jason's debugging "
           "log of verbose=2 has no teamd equivalent; --log-level sets teamd's own log)";
  }
  if (key == "synchronised") {
    if (v == "false") return "";
    return given + " is not honoured: teamd agents run asynchronously (synchronised=false)";
  }
  if (key == "qcache" || key == "qprofiling" || key == "mindinspector")
    return given + " is not honoured: teamd has no query cache, query profiler or mind inspector";
  return given + " is not an option of Jason or teamd: ignored";
}

std::vector<std::string> project_hosts(const MasProject& project) {
  std::vector<std::string> hosts;
  auto add = [&](const std::string& h) {
    if (!h.empty() && std::find(hosts.begin(), hosts.end(), h) == hosts.end()) hosts.push_back(h);
  };
  for (const AgentDecl& decl : project.agents) add(placed_host(decl, ""));
  add(environment_host(project));
  return hosts;
}

std::string placed_host(const AgentDecl& decl, const std::string& default_host) {
  auto it = decl.options.find("at");
  return it == decl.options.end() ? default_host : text_of(it->second);
}

std::string environment_host(const MasProject& project) {
  if (project.environment.is_nil()) return "";
  for (const Term& annot : list_items(project.environment.annots()))
    if (annot.is_string()) return std::string(annot.string_value());
  return "";
}

MasProject part_on_host(const MasProject& project, const std::string& host,
                        const std::string& default_host) {
  MasProject part = project;
  part.agents.clear();
  for (const AgentDecl& decl : project.agents)
    if (placed_host(decl, default_host) == host) part.agents.push_back(decl);
  const std::string env_host = environment_host(project);
  if (!env_host.empty() && env_host != host) part.environment = Term();
  return part;
}

}  // namespace teamd::syntax
