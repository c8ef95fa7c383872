// Robot bindings: which agent drives which robot, from the agents' options in a .mas2j
// (nxt, nxt_name, nxt_profile, nxt_role, nxt_retry, nxt_give_up, nxt_max_found; docs/robots.md),
// and the colour names robots and agents use. Pure functions.
#pragma once

#include <teamd/project.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "protocol/profile.h"
#include "wire/result.h"

namespace teamd::nxt {

// One agent's binding, from its .mas2j options.
struct RobotBinding {
  std::string agent;
  std::string url;                           // nxt="..."
  std::string name;                          // nxt_name, default: the agent's name
  ProfileKind profile = ProfileKind::teamd;  // nxt_profile
  std::optional<RobotRole> role;             // nxt_role, else inferred from nxt_name/agent name
  std::size_t retry = 0;        // nxt_retry: 0 = "forever", else attempts before giving up
  bool exit_on_give_up = true;  // nxt_give_up="exit" (default) | "continue"
  // nxt_max_found: distinct FOUND keys the robot may report; later new keys are ignored
  // (one warning naming the robot). A robot flooding FOUND reports costs at most this many
  // found/4 percepts.
  std::size_t max_found = default_max_found;
  static constexpr std::size_t default_max_found = 1000;
};

// The bindings of a project (agents without `nxt` are skipped). Errors name the agent and
// the option ("agent doctor: nxt_profile must be \"teamd\" or \"legacy\", got ...").
Result<std::vector<RobotBinding>> bindings_from_project(const MasProject& project);
// Role from nxt_role, else "rescuer"/"doctor" in the robot's or agent's name.
std::optional<RobotRole> binding_role(const RobotBinding& binding);

// Colours: LeJOS names ("Red", "Light gray") <-> Jason atoms (red, light_gray).
std::string colour_atom_name(const std::string& lejos_colour);
std::string lejos_colour_name(const std::string& atom_name);

}  // namespace teamd::nxt
