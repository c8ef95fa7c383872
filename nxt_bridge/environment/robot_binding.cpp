// Agents' .mas2j options -> robot bindings; LeJOS colour names <-> atoms.
#include "environment/robot_binding.h"

#include <spdlog/spdlog.h>
#include <teamd/term.h>

#include <array>
#include <cmath>
#include <set>
#include <string_view>

#include "link/link_address.h"
#include "protocol/text_fields.h"

namespace teamd::nxt {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

// An option's text: strings as they are, atoms and numbers printed.
std::optional<std::string> option_text(const AgentDecl& decl, const std::string& key) {
  auto it = decl.options.find(key);
  if (it == decl.options.end()) return std::nullopt;
  const Term& v = it->second;
  if (v.is_string()) return std::string(v.string_value());
  if (v.is_number()) {
    const double n = v.number_value();
    if (n == std::floor(n) && std::fabs(n) < 1e15) return std::to_string(static_cast<long long>(n));
  }
  return to_string(v);
}

constexpr std::array<std::string_view, 13> lejos_colours = {
    "Red",   "Green", "Blue", "Yellow",     "Navy",      "Orange", "White",
    "Black", "Pink",  "Gray", "Light gray", "Dark Gray", "Cyan"};

}  // namespace

std::string colour_atom_name(const std::string& lejos_colour) {
  std::string out = lower(lejos_colour);
  for (char& c : out) {
    if (c == ' ' || c == '-') c = '_';
  }
  if (out.empty() || !(out[0] >= 'a' && out[0] <= 'z')) out = "colour_" + out;
  return out;
}

std::string lejos_colour_name(const std::string& atom_name) {
  for (auto name : lejos_colours) {
    if (colour_atom_name(std::string(name)) == atom_name) return std::string(name);
  }
  std::string out = atom_name;
  for (char& c : out) {
    if (c == '_') c = ' ';
  }
  if (!out.empty() && out[0] >= 'a' && out[0] <= 'z')
    out[0] = static_cast<char>(out[0] - 'a' + 'A');
  return out;
}

namespace {

// Why an nxt="..." address is refused (checked whole at load: `tcp://nonsense` or port
// 99999 was retried for ever); none when it is good.
std::optional<std::string> robot_address_problem(const std::string& url) {
  if (!(url.starts_with("bt://") || url.starts_with("tcp://") || url.starts_with("mem://")))
    return "nxt must be \"bt://ADDR[/CH]\", \"tcp://HOST:PORT\" or \"mem://NAME\", got \"" + url +
           "\"";
  if (auto address = parse_link_address(url); !address)
    return "nxt: " + address.error().message;
  else if (address->scheme == LinkAddress::Scheme::tcp && address->port == 0)
    return "nxt: '" + url + "': port 0 (use 1..65535)";
  return std::nullopt;
}

// What the robot is: nxt_profile and nxt_role.
std::optional<std::string> read_robot_kind(const AgentDecl& decl, RobotBinding& b) {
  if (auto p = option_text(decl, "nxt_profile")) {
    auto kind = parse_profile(*p);
    if (!kind) return "nxt_profile must be \"teamd\" or \"legacy\", got \"" + *p + "\"";
    b.profile = *kind;
  }
  if (auto r = option_text(decl, "nxt_role")) {
    auto role = parse_role(*r);
    if (!role) return "nxt_role must be \"rescuer\" or \"doctor\", got \"" + *r + "\"";
    b.role = *role;
  }
  return std::nullopt;
}

// How the link and the bridge behave: nxt_retry, nxt_give_up, nxt_max_found.
std::optional<std::string> read_link_policy(const AgentDecl& decl, RobotBinding& b) {
  if (auto r = option_text(decl, "nxt_retry")) {
    if (*r == "forever") {
      b.retry = 0;
    } else {
      auto n = parse_unsigned(*r, 1000000);
      if (!n || *n == 0)
        return "nxt_retry must be \"forever\" or a number of attempts (1 or more), got \"" + *r +
               "\"";
      b.retry = static_cast<std::size_t>(*n);
    }
  }
  if (auto g = option_text(decl, "nxt_give_up")) {
    if (*g != "exit" && *g != "continue")
      return "nxt_give_up must be \"exit\" or \"continue\", got \"" + *g + "\"";
    b.exit_on_give_up = *g == "exit";
  }
  if (auto m = option_text(decl, "nxt_max_found")) {
    auto n = parse_unsigned(*m, 1000000);
    if (!n || *n == 0)
      return "nxt_max_found must be a number from 1 to 1000000, got \"" + *m + "\"";
    b.max_found = static_cast<std::size_t>(*n);
  }
  return std::nullopt;
}

// The binding of an agent with nxt="URL" (`names`: the robot names bound so far), or why
// there is none.
Result<RobotBinding> robot_binding_of(const AgentDecl& decl, const std::string& url,
                                      std::set<std::string>& names) {
  auto fail = [&](const std::string& why) {
    return make_error(ErrorKind::bad_address, "agent " + decl.name + ": " + why);
  };
  if (decl.numbered && decl.instances > 1) {
    return fail("#" + std::to_string(decl.instances) + " agents cannot share one robot (nxt=\"" +
                url + "\"); declare one agent per robot");
  }
  RobotBinding b;
  b.agent = decl.numbered ? decl.name + "1" : decl.name;
  b.url = url;
  if (auto why = robot_address_problem(b.url)) return fail(*why);
  b.name = option_text(decl, "nxt_name").value_or(b.agent);
  if (b.name.empty() || b.name.find_first_of(" \t\n") != std::string::npos) {
    return fail("nxt_name must be one word, got \"" + b.name + "\"");
  }
  if (!names.insert(b.name).second) return fail("robot name " + b.name + " is bound twice");
  if (auto why = read_robot_kind(decl, b)) return fail(*why);
  if (auto why = read_link_policy(decl, b)) return fail(*why);
  return b;
}

}  // namespace

Result<std::vector<RobotBinding>> bindings_from_project(const MasProject& project) {
  std::vector<RobotBinding> out;
  std::set<std::string> names;
  for (const AgentDecl& decl : project.agents) {
    auto url = option_text(decl, "nxt");
    if (!url) {
      for (const auto& [key, value] : decl.options) {
        if (key.starts_with("nxt_")) {
          spdlog::warn("agent {}: option {} without nxt=\"...\" is ignored", decl.name, key);
        }
      }
      continue;
    }
    auto binding = robot_binding_of(decl, *url, names);
    if (!binding) return binding.error();
    out.push_back(std::move(*binding));
  }
  return out;
}

std::optional<RobotRole> binding_role(const RobotBinding& b) {
  if (b.role) return b.role;
  for (const std::string& s : {lower(b.name), lower(b.agent)}) {
    if (s.find("rescuer") != std::string::npos) return RobotRole::rescuer;
    if (s.find("doctor") != std::string::npos) return RobotRole::doctor;
  }
  return std::nullopt;
}

}  // namespace teamd::nxt
