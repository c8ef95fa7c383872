// The plan library: plans in source order, indexed by trigger (operator, type, functor,
// arity), with labels for .relevant_plans, .add_plan and .remove_plan. Owned by one agent;
// plans themselves are immutable and shared.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "program/plan.h"
#include "util/expected.h"

namespace teamd {

class PlanLibrary {
 public:
  // Adds a plan at the end (or the beginning); unlabelled plans get Jason's p__N labels.
  // A plan whose label exists is an error, unless it is the same plan (then the source
  // is merged).
  // `label_annots` are added to the label (Jason's source(self), url("file:...")).
  Expected<PlanPtr> add(PlanPtr plan, bool at_beginning = false,
                        const std::vector<Term>& label_annots = {});
  // Takes `source` (a source(S) term) off the label of the plan with this label (its functor
  // and args); the plan is removed when no source is left. True if the label exists.
  bool remove(const Term& label, const Term& source);
  // Adds a plan at the end as it is: its label is known to be new in this library (plans
  // labelled once for every agent of a source file, Agent::labelled_plans).
  void add_labelled(PlanPtr plan);

  // Plans whose trigger has the same operator, type, functor and arity, in order.
  const std::vector<PlanPtr>& candidates(const Trigger& trigger) const;
  bool has_candidates(TriggerOp op, TriggerType type, const Term& literal) const;
  const std::vector<PlanPtr>& all() const { return plans_; }
  // Whether some plan has a goal-state trigger (`^!g[state(S)]`): only then does the agent
  // generate goal-state events.
  bool has_goal_state_plans() const { return goal_state_plans_ > 0; }
  // Whether some plan added has sub-plans (Jason 3): only then are scopes searched.
  bool has_subplans() const { return subplan_plans_ > 0; }

 private:
  struct Key {
    TriggerOp op;
    TriggerType type;
    AtomId functor;
    std::uint32_t arity;
    bool negated;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t{k.functor} << 20) ^ (std::size_t{k.arity} << 4) ^
             (static_cast<std::size_t>(k.op) << 2) ^ (static_cast<std::size_t>(k.type) << 1) ^
             k.negated;
    }
  };
  static Key key_of(TriggerOp op, TriggerType type, const Term& literal) {
    return {op, type, literal.functor(), static_cast<std::uint32_t>(literal.arity()),
            literal.negated()};
  }
  static PlanPtr with_label(const Plan& plan, const Term& annots);
  static PlanPtr with_labelled_subplans(const PlanPtr& plan);
  void replace(PlanPtr& slot, PlanPtr plan);
  // Plans by a hash of their content (trigger, context, body) and of their label.
  static std::size_t content_hash(const Plan& plan);
  const Plan* find_label(const Term& label) const;
  PlanPtr& slot_of(const Plan* plan);
  void index_identity(const PlanPtr& plan, std::size_t content);
  void unindex_identity(const Plan* plan);

  void count(const Plan& plan);

  std::vector<PlanPtr> plans_;
  // By trigger key; the plans of variable triggers (`+!X`) also under a key of their own
  // and in every list of their operator and type (see plan_library.cpp).
  std::unordered_map<Key, std::vector<PlanPtr>, KeyHash> index_;
  std::uint32_t var_plans_ = 0;
  std::uint32_t goal_state_plans_ = 0;
  std::uint32_t subplan_plans_ = 0;
  std::unordered_multimap<std::size_t, const Plan*> by_content_, by_label_;
};

}  // namespace teamd
