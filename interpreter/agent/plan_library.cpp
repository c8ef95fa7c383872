// Plan storage in order, the trigger index, and Jason's label rules.
#include "agent/plan_library.h"

#include <algorithm>
#include <atomic>
#include <span>

#include "agent/plan_text.h"
#include "terms/annotated_var.h"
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

// Jason's variable triggers (`+!X`, `-!P[error(E)]`): such a plan is a candidate for
// every event of its operator and type. It is kept under its own key (var_key), for the
// events of keys without plans, and in every list of its operator and type, in library
// order, as Jason's PlanLibrary does.
template <class Key>
Key var_key(TriggerOp op, TriggerType type) {
  return Key{op, type, avar_functor, ~std::uint32_t{0}, false};
}

template <class Index>
void index_plan(Index& index, const PlanPtr& plan, bool at_beginning) {
  using Key = typename Index::key_type;
  const Trigger& t = plan->trigger;
  auto put = [&](std::vector<PlanPtr>& slot) {
    if (at_beginning) {
      slot.insert(slot.begin(), plan);
    } else {
      slot.push_back(plan);
    }
  };
  const Key own_var_key = var_key<Key>(t.op, t.type);
  if (is_var_literal(t.literal)) [[unlikely]] {
    for (auto& [key, slot] : index)
      if (key.op == t.op && key.type == t.type && !(key == own_var_key)) put(slot);
    put(index[own_var_key]);
    return;
  }
  const Key key{t.op, t.type, t.literal.functor(), static_cast<std::uint32_t>(t.literal.arity()),
                t.literal.negated()};
  auto [it, added] = index.try_emplace(key);
  if (added) {  // a new key starts with the variable plans of its operator and type
    if (auto vars = index.find(own_var_key); vars != index.end()) it->second = vars->second;
  }
  put(it->second);
}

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
  index_plan(index_, plan, at_beginning);
  count(*plan);
  return plan;
}

void PlanLibrary::add_labelled(PlanPtr plan) {
  index_plan(index_, plan, false);
  count(*plan);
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
  var_plans_ = goal_state_plans_ = 0;
  for (const PlanPtr& p : plans_) {
    index_plan(index_, p, false);
    count(*p);
  }
}

void PlanLibrary::count(const Plan& plan) {
  if (is_var_literal(plan.trigger.literal)) ++var_plans_;
  if (plan.trigger.op == TriggerOp::goal_state) ++goal_state_plans_;
}

const std::vector<PlanPtr>& PlanLibrary::candidates(const Trigger& trigger) const {
  static const std::vector<PlanPtr> none;
  auto it = index_.find(key_of(trigger.op, trigger.type, trigger.literal));
  if (it == index_.end() && var_plans_ > 0) [[unlikely]]
    it = index_.find(var_key<Key>(trigger.op, trigger.type));
  return it == index_.end() ? none : it->second;
}

bool PlanLibrary::has_candidates(TriggerOp op, TriggerType type, const Term& literal) const {
  auto it = index_.find(key_of(op, type, literal));
  if (it == index_.end() && var_plans_ > 0) [[unlikely]]
    it = index_.find(var_key<Key>(op, type));
  return it != index_.end() && !it->second.empty();
}

}  // namespace teamd
