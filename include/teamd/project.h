// A `.mas2j` project after parsing: the MAS name, infrastructure, environment and the
// agent declarations with their options. Plain data; the runtime builds agents from it and
// environments read it (EnvironmentHost::project(): the NXT bridge's robot options).
#pragma once

#include <teamd/source_pos.h>
#include <teamd/term.h>

#include <map>
#include <string>
#include <vector>

namespace teamd {

struct AgentDecl {
  std::string name;
  std::string source_file;              // resolved path of the .asl (name + ".asl" when omitted)
  std::map<std::string, Term> options;  // Jason's (beliefs, goals, verbose, ...) and free ones
  std::string arch_class;               // agentArchClass, empty when not given
  std::string agent_class;              // agentClass, empty when not given
  int instances = 1;                    // #N: agents name1..nameN (just name when 1 and no #)
  bool numbered = false;                // true when #N was given
  SourcePos pos;
};

struct MasProject {
  std::string name;
  std::string file;     // path of the .mas2j
  Term infrastructure;  // e.g. Centralised, nil when not given
  Term environment;     // e.g. my.Env(1, "a"), nil when not given
  std::vector<AgentDecl> agents;
  std::vector<std::string> asl_source_paths;  // aslSourcePath entries, resolved
  Term execution_control;                     // nil when not given
};

}  // namespace teamd
