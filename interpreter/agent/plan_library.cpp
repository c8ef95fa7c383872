// Plan storage in order, the trigger index, and Jason's label rules.
#include "agent/plan_library.h"

#include <algorithm>
#include <atomic>
#include <span>

#include "agent/plan_text.h"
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

// Jason's Plan.equals: the same trigger, context and body, whatever the labels.
bool same_plan(const Plan& a, const Plan& b) {
  if (a.trigger.op != b.trigger.op || a.trigger.type != b.trigger.type) return false;
  if (!equal_terms(a.trigger.literal, b.trigger.literal) || !equal_terms(a.context, b.context))
    return false;
  Plan unlabelled_a = a, unlabelled_b = b;
  unlabelled_a.label = Term();
  unlabelled_b.label = Term();
  return plan_to_string(unlabelled_a) == plan_to_string(unlabelled_b);
}

bool is_source_annot(const Term& annot) {
  return annot.is_structure() && annot.arity() == 1 && annot.functor() == atoms::source;
}

// Jason's p__N labels come from one counter for the whole process (a static in Jason's
// PlanLibrary), so plans passed between agents (tellHow, askHow) keep distinct labels.
std::atomic<std::size_t> next_label{1};

}  // namespace

Expected<PlanPtr> PlanLibrary::add(PlanPtr plan, bool at_beginning,
                                   const std::vector<Term>& label_annots) {
  // Jason adds an equal plan (same trigger, context, body) once: a second add, e.g. the same
  // tellHow from another agent, only adds its source to the stored plan's label.
  for (PlanPtr& existing : plans_) {
    if (!same_plan(*existing, *plan)) continue;
    Term annots = existing->label.annots();
    for (const Term& a : label_annots) annots = add_annot(annots, a);
    if (!equal_terms(annots, existing->label.annots())) replace(existing, with_label(*existing, annots));
    return existing;
  }
  if (plan->label.is_nil() || !label_annots.empty()) {
    Term label = plan->label;
    // No label, or annotations without a name (`@[atomic]`): a generated name.
    if (label.is_nil() || atom_name(label.functor()).empty()) {
      const Term kept = label.annots();
      do {
        label = Term::atom("p__" + std::to_string(next_label.fetch_add(1)));
      } while (std::any_of(plans_.begin(), plans_.end(),
                           [&](const PlanPtr& p) { return same_label(p->label, label); }));
      label = with_annots(label, kept);
    }
    Term annots = label.annots();
    for (const Term& a : label_annots) annots = add_annot(annots, a);
    auto labelled = std::make_shared<Plan>(*plan);
    labelled->label = with_annots(label, annots);
    plan = std::move(labelled);
  }
  for (const PlanPtr& existing : plans_)
    if (same_label(existing->label, plan->label))
      return Error{"there already is a plan with label " + to_string(plan->label)};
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

// Jason: the source is taken off the plan's label; the plan goes when no source is left.
bool PlanLibrary::remove(const Term& label, const Term& source) {
  auto it = std::find_if(plans_.begin(), plans_.end(),
                         [&](const PlanPtr& p) { return same_label(p->label, label); });
  if (it == plans_.end()) return false;
  std::vector<Term> kept;
  bool had_source = false, other_sources = false;
  for (const Term& annot : list_items((*it)->label.annots())) {
    if (is_source_annot(annot) && equal_terms(annot, source)) {
      had_source = true;
      continue;
    }
    if (is_source_annot(annot)) other_sources = true;
    kept.push_back(annot);
  }
  if (!had_source) return true;
  if (!other_sources) {
    plans_.erase(it);
    rebuild_index();
    return true;
  }
  replace(*it, with_label(**it, Term::list(std::span<const Term>(kept))));
  return true;
}

PlanPtr PlanLibrary::with_label(const Plan& plan, const Term& annots) {
  auto relabelled = std::make_shared<Plan>(plan);
  relabelled->label = with_annots(plan.label, annots);
  return relabelled;
}

void PlanLibrary::replace(PlanPtr& slot, PlanPtr plan) {
  slot = std::move(plan);
  rebuild_index();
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
