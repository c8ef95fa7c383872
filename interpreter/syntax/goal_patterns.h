// Jason's goal-pattern block directives, `{ begin dg(g) } plans { end }` and bdg, ebdg, bc,
// smc, rc, omc, mg, sga (its asSyntax/patterns/goal): the plans and beliefs each makes of a block.
#pragma once

#include <string_view>
#include <vector>

#include "program/program.h"
#include "teamd/expected.h"

namespace teamd::syntax {

// Whether `name` is one of the goal-pattern directives.
bool is_goal_pattern(std::string_view name);

struct PatternPlan {
  PlanPtr plan;
  bool from_block = false;  // one of the block's own plans (changed or not), else a plan made here
};

struct PatternExpansion {
  std::vector<PatternPlan> plans;  // in Jason's order
  std::vector<Clause> beliefs;     // mg's initial belief
};

// What `directive` (as written, its variables named: dg(g), bc(at(X,Y), ebdg(at(X,Y))), ...)
// makes of the block's plans, as Jason 3.3.2 does: the plans it adds parsed from the same text
// Jason builds (no source file), the block's plans for the goal with `?goal` appended (dg,
// bdg, bc, smc, rc, omc, mg) or guarded by `p__f(i, goal)` (ebdg); sga ignores the block.
// The block's beliefs and initial goals are not kept (nor are they in Jason). The error
// says what is wrong with the directive's arguments.
Expected<PatternExpansion> expand_goal_pattern(const Term& directive,
                                               const std::vector<PlanPtr>& block);

}  // namespace teamd::syntax
