// Plan storage in order, the trigger index, and Jason's label rules.
#include "agent/plan_library.h"

#include <algorithm>
#include <atomic>

#include "terms/term_order.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

bool same_label(const Term& a, const Term& b) {
  if (a.functor() != b.functor() || a.arity() != b.arity()) return false;
  for (std::size_t i = 0; i < a.arity(); ++i)
    if (!equal_terms(a.args()[i], b.args()[i])) return false;
  return true;
}

// Jason's p__N labels come from one counter for the whole process (a static in Jason's
// PlanLibrary), so plans passed between agents (tellHow, askHow) keep distinct labels.
std::atomic<std::size_t> next_label{1};

}  // namespace

Expected<PlanPtr> PlanLibrary::add(PlanPtr plan, bool at_beginning,
                                   const std::vector<Term>& label_annots) {
  if (plan->label.is_nil() || !label_annots.empty()) {
    Term label = plan->label;
    if (label.is_nil()) {
      do {
        label = Term::atom("p__" + std::to_string(next_label.fetch_add(1)));
      } while (std::any_of(plans_.begin(), plans_.end(),
                           [&](const PlanPtr& p) { return same_label(p->label, label); }));
    }
    Term annots = label.annots();
    for (const Term& a : label_annots) annots = add_annot(annots, a);
    auto labelled = std::make_shared<Plan>(*plan);
    labelled->label = with_annots(label, annots);
    plan = std::move(labelled);
  }
  {
    for (const PlanPtr& existing : plans_)
      if (same_label(existing->label, plan->label))
        return Error{"there already is a plan with label " + to_string(plan->label)};
  }
  if (at_beginning) {
    plans_.insert(plans_.begin(), plan);
  } else {
    plans_.push_back(plan);
  }
  auto& slot = index_[key_of(plan->trigger.op, plan->trigger.type, plan->trigger.literal)];
  if (at_beginning) {
    slot.insert(slot.begin(), plan);
  } else {
    slot.push_back(plan);
  }
  return plan;
}

void PlanLibrary::add_labelled(PlanPtr plan) {
  index_[key_of(plan->trigger.op, plan->trigger.type, plan->trigger.literal)].push_back(plan);
  plans_.push_back(std::move(plan));
}

bool PlanLibrary::remove(const Term& label, const Term& source) {
  (void)source;
  auto it = std::find_if(plans_.begin(), plans_.end(),
                         [&](const PlanPtr& p) { return same_label(p->label, label); });
  if (it == plans_.end()) return false;
  plans_.erase(it);
  rebuild_index();
  return true;
}

void PlanLibrary::rebuild_index() {
  index_.clear();
  for (const PlanPtr& p : plans_)
    index_[key_of(p->trigger.op, p->trigger.type, p->trigger.literal)].push_back(p);
}

const std::vector<PlanPtr>& PlanLibrary::candidates(const Trigger& trigger) const {
  static const std::vector<PlanPtr> none;
  auto it = index_.find(key_of(trigger.op, trigger.type, trigger.literal));
  return it == index_.end() ? none : it->second;
}

bool PlanLibrary::has_candidates(TriggerOp op, TriggerType type, const Term& literal) const {
  auto it = index_.find(key_of(op, type, literal));
  return it != index_.end() && !it->second.empty();
}

}  // namespace teamd
