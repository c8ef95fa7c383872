// Plans as the interpreter runs them: trigger, context, and a body of steps, with
// variables numbered 0..var_count-1 across label, trigger, context and body.
// Immutable once built and shared between agents and intentions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "program/source_pos.h"
#include "terms/term.h"

namespace teamd {

enum class TriggerOp : std::uint8_t { add, remove, goal_state };  // + - ^ (^!g[state(S)])
enum class TriggerType : std::uint8_t { belief, achieve, test };  // b !g ?g

struct Trigger {
  TriggerOp op = TriggerOp::add;
  TriggerType type = TriggerType::belief;
  Term literal;
};

// "+!g(X)" and so on, as Jason prints triggers.
std::string to_string(const Trigger& trigger);

enum class StepKind : std::uint8_t {
  action,                   // act(X): an environment action
  internal_action,          // .name(...) or lib.name(...)
  achieve,                  // !g
  achieve_new_focus,        // !!g
  test,                     // ?g
  add_belief,               // +b   (Jason: adds at the beginning)
  add_belief_new_focus,     // ++b
  add_belief_front,         // +<b
  add_belief_end,           // +>b
  remove_belief,            // -b
  remove_belief_new_focus,  // --b
  replace_belief,           // -+b
  constraint,               // X = Y + 1, X > 3, a formula evaluated as a test
  if_,                      // if (c) {..} elif (c) {..} else {..}
  while_,                   // while (c) {..}
  for_,                     // for (c) {..}
  fork_and,                 // B1 |&| B2: waits for every branch
  fork_or,                  // B1 ||| B2: waits for the first branch, drops the others
};

struct Step;
using Body = std::vector<Step>;
using BodyPtr = std::shared_ptr<const Body>;

// One guarded body of a control step: if/elif branches, the while or for body, or a
// fork branch (its condition is nil).
struct Branch {
  Term condition;
  BodyPtr body;
};

struct Step {
  StepKind kind = StepKind::action;
  Term term;                     // the literal, goal, belief or formula (simple steps)
  std::vector<Branch> branches;  // control steps
  BodyPtr else_body;             // if_: the else branch, may be null
  SourcePos pos;
};

struct Plan {
  Term label;  // nil when the source gave none (then a label is generated on load)
  Trigger trigger;
  Term context;  // atom `true` when the plan has none
  BodyPtr body;  // never null; empty for `<- true` or no body
  std::uint32_t var_count = 0;
  std::vector<AtomId> var_names;  // by index, for diagnostics
  SourcePos pos;
  // Jason's line of the plan (.intention's code_line): its label's, else that of the ':',
  // '<:', '<-' or '.' after its trigger; 0 when unknown (then pos.line).
  std::uint32_t code_line = 0;
  bool atomic = false;  // label annotated [atomic]
  // Jason 3's goal condition `<: C`: nil when the plan has none. The goal is achieved as
  // soon as C holds (with the bindings the plan had when it was chosen); a body that ends
  // first leaves the intention waiting for C.
  Term goal_condition;
  // Jason 3's sub-plans `+!g <- b. { plans }`: relevant only while this plan runs. Their
  // variables continue this plan's numbering (a name shared with it is the same variable,
  // bound as this plan was when it was chosen).
  std::vector<std::shared_ptr<const Plan>> subplans;
};

using PlanPtr = std::shared_ptr<const Plan>;

}  // namespace teamd
