// An agent's program after parsing and lowering: initial beliefs and rules, initial
// goals, plans, in source order (includes expanded in place). Plain data.
#pragma once

#include <string>
#include <vector>

#include "program/plan.h"

namespace teamd {

// A fact (body is atom `true`) or a rule `head :- body`, variables numbered per clause.
struct Clause {
  Term head;
  Term body;
  std::uint32_t var_count = 0;
  SourcePos pos;
  bool is_rule() const { return !(body.is_atom() && body.atom_id() == atoms::true_); }
};

struct InitialGoal {
  Term literal;
  std::uint32_t var_count = 0;
  SourcePos pos;
};

struct AgentProgram {
  std::vector<Clause> beliefs;  // facts and rules
  std::vector<InitialGoal> goals;
  std::vector<PlanPtr> plans;
  std::vector<std::string> files;  // the agent file and every file it included
  // { register_function("name", Arity, "rule") }: `name(A1..An)` in an expression is the
  // R of the first solution of rule(A1, ..., An, R) (Jason's RuleToFunction).
  struct Function {
    AtomId name;
    std::uint32_t arity;
    AtomId rule;
  };
  std::vector<Function> functions;
  // When as long as `plans`: the rank of each plan in the order Jason numbers plans without
  // a label (p__N): a goal-pattern block's own plans before the plans its directive adds.
  std::vector<std::uint32_t> label_order;
};

}  // namespace teamd
