// Belief base storage, annotation merging and removal.
#include "logic/belief_base.h"

#include "logic/bindings.h"
#include "logic/unify.h"
#include "terms/term_order.h"

namespace teamd {
namespace {

bool same_literal_part(const Term& a, const Term& b) {
  if (a.functor() != b.functor() || a.arity() != b.arity() || a.negated() != b.negated())
    return false;
  for (std::size_t i = 0; i < a.arity(); ++i)
    if (!equal_terms(a.args()[i], b.args()[i])) return false;
  return true;
}

bool contains_annot(const Term& annots, const Term& annot) {
  for (const Term* c = &annots; c->is_cons(); c = &c->tail())
    if (equal_terms(c->head(), annot)) return true;
  return false;
}

}  // namespace

bool has_source(const Term& literal) {
  for (const Term* c = &literal.annots(); c->is_cons(); c = &c->tail())
    if (c->head().is_structure() && c->head().functor() == atoms::source) return true;
  return false;
}

BeliefSnapshot BeliefBase::candidates(const Term& literal) const {
  static const BeliefSnapshot empty = std::make_shared<const std::vector<BeliefPtr>>();
  auto it = index_.find(key_of(literal));
  if (it == index_.end()) return empty;
  return it->second;
}

std::vector<BeliefPtr>& BeliefBase::writable(const Key& key) {
  auto& slot = index_[key];
  if (!slot) {
    slot = std::make_shared<std::vector<BeliefPtr>>();
  } else if (slot.use_count() > 1) {
    slot = std::make_shared<std::vector<BeliefPtr>>(*slot);
  }
  return *slot;
}

std::optional<Term> BeliefBase::add(const Term& literal, Where where) {
  auto& beliefs = writable(key_of(literal));
  for (auto& existing : beliefs) {
    if (existing->is_rule() || !same_literal_part(existing->literal, literal)) continue;
    Term merged = existing->literal.annots();
    std::vector<Term> added;
    for (const Term* c = &literal.annots(); c->is_cons(); c = &c->tail()) {
      if (contains_annot(merged, c->head())) continue;
      merged = add_annot(merged, c->head());
      added.push_back(c->head());
    }
    if (added.empty()) return std::nullopt;
    existing = std::make_shared<const Belief>(
        Belief{with_annots(literal, merged), Term::atom(atoms::true_), 0});
    Term delta;
    for (const Term& a : added) delta = add_annot(delta, a);
    return with_annots(literal, delta);
  }
  auto belief = std::make_shared<const Belief>(
      Belief{literal, Term::atom(atoms::true_), var_span(literal)});
  if (where == Where::front) {
    beliefs.insert(beliefs.begin(), std::move(belief));
  } else {
    beliefs.push_back(std::move(belief));
  }
  ++size_;
  return literal;
}

void BeliefBase::add_rule(const Clause& rule) {
  writable(key_of(rule.head))
      .push_back(std::make_shared<const Belief>(Belief{rule.head, rule.body, rule.var_count}));
  ++size_;
}

std::optional<Term> BeliefBase::remove(const Term& literal) {
  auto it_key = index_.find(key_of(literal));
  if (it_key == index_.end()) return std::nullopt;
  auto& beliefs = writable(key_of(literal));
  const std::uint32_t pattern_vars = var_span(literal);
  for (auto it = beliefs.begin(); it != beliefs.end(); ++it) {
    const Belief& b = **it;
    if (b.is_rule()) continue;
    Bindings env;
    const std::uint32_t belief_offset = env.allocate(pattern_vars + b.var_count);
    if (!unify(literal, 0, b.literal, belief_offset + pattern_vars, env)) continue;
    // Remove the pattern's annotations (as instantiated) from the belief.
    const Term removed_annots = resolve(literal.annots(), 0, env);
    Term kept;
    Term removed;
    for (const Term* c = &b.literal.annots(); c->is_cons(); c = &c->tail()) {
      if (contains_annot(removed_annots, c->head())) {
        removed = add_annot(removed, c->head());
      } else {
        kept = add_annot(kept, c->head());
      }
    }
    if (removed.is_nil()) continue;
    const Term removed_literal = with_annots(b.literal, removed);
    bool keep_any_source = false;
    for (const Term* c = &kept; c->is_cons(); c = &c->tail())
      if (c->head().is_structure() && c->head().functor() == atoms::source) keep_any_source = true;
    if (!keep_any_source) {
      beliefs.erase(it);
      --size_;
    } else {
      *it = std::make_shared<const Belief>(Belief{with_annots(b.literal, kept), b.body, b.var_count});
    }
    return removed_literal;
  }
  return std::nullopt;
}

std::vector<Term> BeliefBase::abolish(const Term& pattern) {
  std::vector<Term> removed;
  auto it_key = index_.find(key_of(pattern));
  if (it_key == index_.end()) return removed;
  auto& beliefs = writable(key_of(pattern));
  const std::uint32_t pattern_vars = var_span(pattern);
  for (auto it = beliefs.begin(); it != beliefs.end();) {
    Bindings env;
    env.allocate(pattern_vars + (*it)->var_count);
    if (!(*it)->is_rule() && unify(pattern, 0, (*it)->literal, pattern_vars, env)) {
      removed.push_back((*it)->literal);
      it = beliefs.erase(it);
      --size_;
    } else {
      ++it;
    }
  }
  return removed;
}

std::vector<BeliefPtr> BeliefBase::all() const {
  std::vector<BeliefPtr> out;
  for (const auto& [key, beliefs] : index_) out.insert(out.end(), beliefs->begin(), beliefs->end());
  return out;
}

}  // namespace teamd
