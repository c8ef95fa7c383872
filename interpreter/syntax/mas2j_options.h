// The agent options of a .mas2j ([verbose=2, events=requeue, ...]) checked against what teamd
// honours: each option Jason knows but teamd runs differently gets a warning at its position.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "program/mas_project.h"
#include "terms/term.h"

namespace teamd::syntax {

// The warning for agent option `key` = `value`, or "" when teamd honours it (Jason's default
// values, beliefs/goals/tro, teamd's own limits and plan trust).
std::string agent_option_warning(const std::string& key, const Term& value);

// Placement on hosts (Jason's `agents: doctor1 doctor.asl at "pi2";`, `environment: E at "h"`):
// the hosts the project names, in the order they first appear.
std::vector<std::string> project_hosts(const MasProject& project);
// Where a declaration's agents run: its `at`, else `default_host`.
std::string placed_host(const AgentDecl& decl, const std::string& default_host);
// The environment's host (`environment: E at "h"`), "" when it runs on every host.
std::string environment_host(const MasProject& project);
// The part of `project` that runs on `host`: its agents, and the environment if it is there.
MasProject part_on_host(const MasProject& project, const std::string& host,
                        const std::string& default_host);

}  // namespace teamd::syntax
