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

// What same_label compares: functor, arity and arguments (an annotated label is a structure,
// a bare one an atom: hash_term tells those apart).
std::size_t label_hash(const Term& label) {
  std::size_t h = std::size_t{label.functor()} * 1000003u + label.arity();
  for (std::size_t i = 0; i < label.arity(); ++i) h = h * 1000003u ^ hash_term(label.args()[i]);
  return h;
}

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

// The content and label indexes hold every plan, or are rebuilt: add_labelled() leaves its
// plans out of them.
template <class Index, class Map>
void index_all(const std::vector<PlanPtr>& plans, Index index, Map& by_content, Map& by_label) {
  if (by_content.size() == plans.size()) return;
  by_content.clear();
  by_label.clear();
  for (const PlanPtr& p : plans) index(p);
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
  // tellHow from another agent, only adds its source to the stored plan's label. Found by
  // a hash of the plan's content, and labels by theirs: adding is near-linear (200,000
  // plans compared each with every other before).
  index_all(
      plans_, [this](const PlanPtr& p) { return index_identity(p, content_hash(*p)); }, by_content_,
      by_label_);
  const std::size_t content = content_hash(*plan);
  auto [from, to] = by_content_.equal_range(content);
  for (auto it = from; it != to; ++it) {
    if (!same_plan(*it->second, *plan)) continue;
    PlanPtr& existing = slot_of(it->second);
    Term annots = existing->label.annots();
    for (const Term& a : label_annots) annots = add_annot(annots, a);
    if (!equal_terms(annots, existing->label.annots()))
      replace(existing, with_label(*existing, annots));
    return existing;
  }
  if (!plan->subplans.empty()) plan = with_labelled_subplans(plan);
  if (plan->label.is_nil() || !label_annots.empty()) {
    Term label = plan->label;
    // No label, or annotations without a name (`@[atomic]`): a generated name.
    if (label.is_nil() || atom_name(label.functor()).empty()) {
      const Term kept = label.annots();
      do {
        label = Term::atom("p__" + std::to_string(next_label.fetch_add(1)));
      } while (find_label(label));
      label = with_annots(label, kept);
    }
    Term annots = label.annots();
    for (const Term& a : label_annots) annots = add_annot(annots, a);
    auto labelled = std::make_shared<Plan>(*plan);
    labelled->label = with_annots(label, annots);
    plan = std::move(labelled);
  }
  if (find_label(plan->label))
    return Error{"there already is a plan with label " + to_string(plan->label)};
  if (at_beginning) {
    plans_.insert(plans_.begin(), plan);
  } else {
    plans_.push_back(plan);
  }
  index_plan(index_, plan, at_beginning);
  count(*plan);
  index_identity(plan, content);
  return plan;
}

std::size_t PlanLibrary::content_hash(const Plan& plan) {
  std::size_t h = hash_term(plan.trigger.literal);
  h = h * 31 + static_cast<std::size_t>(plan.trigger.op) * 7 +
      static_cast<std::size_t>(plan.trigger.type);
  h = h * 1000003u ^ hash_term(plan.context);
  // The simple steps' terms and every step's kind: cheap, and plans that differ only inside
  // control steps just share a hash (same_plan tells them apart).
  if (plan.body) {
    for (const Step& step : *plan.body) {
      h = h * 31 + static_cast<std::size_t>(step.kind);
      if (step.branches.empty()) h = h * 1000003u ^ hash_term(step.term);
    }
  }
  return h;
}

const Plan* PlanLibrary::find_label(const Term& label) const {
  auto [from, to] = by_label_.equal_range(label_hash(label));
  for (auto it = from; it != to; ++it)
    if (same_label(it->second->label, label)) return it->second;
  return nullptr;
}

PlanPtr& PlanLibrary::slot_of(const Plan* plan) {
  return *std::find_if(plans_.begin(), plans_.end(),
                       [&](const PlanPtr& p) { return p.get() == plan; });
}

void PlanLibrary::index_identity(const PlanPtr& plan, std::size_t content) {
  by_content_.emplace(content, plan.get());
  if (!plan->label.is_nil()) by_label_.emplace(label_hash(plan->label), plan.get());
}

void PlanLibrary::unindex_identity(const Plan* plan) {
  const auto erase_from = [plan](auto& map, std::size_t key) {
    auto [from, to] = map.equal_range(key);
    for (auto it = from; it != to; ++it) {
      if (it->second == plan) {
        map.erase(it);
        return;
      }
    }
  };
  erase_from(by_content_, content_hash(*plan));
  if (!plan->label.is_nil()) erase_from(by_label_, label_hash(plan->label));
}

// Not indexed by content here: an agent's own plans come this way, once per agent (100,000
// agents of one file), and most libraries never see add() or remove(); those index every
// plan on their first call (index_all).
void PlanLibrary::add_labelled(PlanPtr plan) {
  index_plan(index_, plan, false);
  count(*plan);
  plans_.push_back(std::move(plan));
}

// Jason: the source is taken off the plan's label; the plan goes when no source is left.
bool PlanLibrary::remove(const Term& label, const Term& source) {
  index_all(
      plans_, [this](const PlanPtr& p) { return index_identity(p, content_hash(*p)); }, by_content_,
      by_label_);
  const Plan* found = find_label(label);
  if (!found) return false;
  auto it = std::find_if(plans_.begin(), plans_.end(),
                         [&](const PlanPtr& p) { return p.get() == found; });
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
    unindex_identity(it->get());
    const PlanPtr gone = *it;
    const auto erase_in = [&](std::vector<PlanPtr>& plans) {
      plans.erase(std::remove(plans.begin(), plans.end(), gone), plans.end());
    };
    if (is_var_literal(gone->trigger.literal)) [[unlikely]] {
      for (auto& entry : index_) erase_in(entry.second);
      --var_plans_;
    } else {
      erase_in(index_[key_of(gone->trigger.op, gone->trigger.type, gone->trigger.literal)]);
    }
    if (gone->trigger.op == TriggerOp::goal_state) --goal_state_plans_;
    plans_.erase(it);
    return true;
  }
  replace(*it, with_label(**it, Term::list(std::span<const Term>(kept))));
  return true;
}

// Sub-plans get p__N labels as Jason's inner plan libraries give them (from the same counter).
PlanPtr PlanLibrary::with_labelled_subplans(const PlanPtr& plan) {
  auto copy = std::make_shared<Plan>(*plan);
  for (PlanPtr& inner : copy->subplans) {
    if (!inner->subplans.empty()) inner = with_labelled_subplans(inner);
    if (inner->label.is_nil() || atom_name(inner->label.functor()).empty()) {
      auto labelled = std::make_shared<Plan>(*inner);
      labelled->label = with_annots(Term::atom("p__" + std::to_string(next_label.fetch_add(1))),
                                    inner->label.annots());
      inner = std::move(labelled);
    }
  }
  return copy;
}

PlanPtr PlanLibrary::with_label(const Plan& plan, const Term& annots) {
  auto relabelled = std::make_shared<Plan>(plan);
  relabelled->label = with_annots(plan.label, annots);
  return relabelled;
}

// In place, in the trigger index too (rebuilding it made a flood of the same tellHow from
// many agents quadratic). A variable trigger's plan sits in every list of its operator and
// type (index_plan), other plans in the list of their key only.
void PlanLibrary::replace(PlanPtr& slot, PlanPtr plan) {
  unindex_identity(slot.get());
  const auto swap_in = [&](std::vector<PlanPtr>& plans) {
    std::replace(plans.begin(), plans.end(), slot, plan);
  };
  if (is_var_literal(slot->trigger.literal)) [[unlikely]] {
    for (auto& entry : index_) swap_in(entry.second);
  } else {
    swap_in(index_[key_of(slot->trigger.op, slot->trigger.type, slot->trigger.literal)]);
  }
  index_identity(plan, content_hash(*plan));
  slot = std::move(plan);
}

void PlanLibrary::count(const Plan& plan) {
  if (!plan.subplans.empty()) ++subplan_plans_;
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
