// Belief base storage, annotation merging and removal.
#include "logic/belief_base.h"

#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <string>

#include "logic/bindings.h"
#include "logic/unify.h"
#include "terms/namespace.h"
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

// Beliefs of one key are indexed by their first argument from this many on.
constexpr std::size_t first_index_threshold = 16;

// A hash of a first argument that equal (unifiable ground) values share; nothing for a
// variable or a term whose unifiers cannot be told by a hash (lists, expressions).
std::optional<std::uint64_t> first_arg_hash(const Term& t) {
  switch (t.kind()) {
    case TermKind::atom:  // an atom unifies with a structure of no arguments (a[x])
    case TermKind::structure:
      return (std::uint64_t{1} << 56) ^ (std::uint64_t{t.functor()} << 9) ^ (t.arity() << 1) ^
             std::uint64_t{t.negated()};
    case TermKind::number: {
      double v = t.number_value();
      if (v == 0) v = 0;  // -0.0 unifies with 0.0
      return (std::uint64_t{2} << 56) ^ std::hash<double>{}(v);
    }
    case TermKind::string:
      return (std::uint64_t{3} << 56) ^ std::hash<std::string_view>{}(t.string_value());
    default:
      return std::nullopt;
  }
}

std::optional<std::uint64_t> first_arg_hash_of(const Belief& b) {
  if (b.literal.arity() == 0) return std::nullopt;
  return first_arg_hash(b.literal.arg(0));
}

bool unhashable(const Belief& b) { return b.literal.arity() > 0 && !first_arg_hash_of(b); }

const Term* first_arg_of(const Term& literal) {
  return literal.arity() > 0 ? &literal.arg(0) : nullptr;
}

bool literal_args_ground(const Term& literal) {
  for (const Term& a : literal.args())
    if (!a.is_ground()) return false;
  return true;
}

const BeliefSnapshot& empty_snapshot() {
  static const BeliefSnapshot empty = std::make_shared<const std::vector<BeliefPtr>>();
  return empty;
}

// `annots` as a list; kept sorted as add_annot keeps them (they are unless a literal came
// in unsorted, when add_annot's insertion order is the one to reproduce).
Term annot_list(std::span<const Term> annots) {
  for (std::size_t i = 1; i < annots.size(); ++i) {
    if (compare_terms(annots[i - 1], annots[i]) >= 0) {
      Term list;
      for (const Term& a : annots) list = add_annot(list, a);
      return list;
    }
  }
  return Term::list(annots);
}

}  // namespace

bool has_source(const Term& literal) {
  for (const Term* c = &literal.annots(); c->is_cons(); c = &c->tail())
    if (c->head().is_structure() && c->head().functor() == atoms::source) return true;
  return false;
}

BeliefSnapshot BeliefBase::candidates(const Term& literal) const {
  return candidates(literal, nullptr);
}

BeliefSnapshot BeliefBase::candidates(const Term& literal, const Term* first_arg) const {
  auto it = index_.find(key_of(literal));
  if (it == index_.end()) return empty_snapshot();
  return matching(it->second, first_arg);
}

BeliefSnapshot BeliefBase::matching(const Entry& e, const Term* first_arg) const {
  if (!first_arg || e.all->size() < first_index_threshold || e.unhashable > 0) return e.all;
  const auto hash = first_arg_hash(*first_arg);
  if (!hash) return e.all;
  if (!e.indexed && !build_first_index(e)) return e.all;
  auto bucket = e.by_first.find(*hash);
  return bucket == e.by_first.end() ? empty_snapshot() : bucket->second;
}

bool BeliefBase::build_first_index(const Entry& e) const {
  std::unordered_map<std::uint64_t, Beliefs> by_first;
  for (const BeliefPtr& b : *e.all) {
    const auto hash = first_arg_hash_of(*b);
    if (!hash) return false;  // a variable first argument matches every look-up
    auto& bucket = by_first[*hash];
    if (!bucket) bucket = std::make_shared<std::vector<BeliefPtr>>();
    bucket->push_back(b);
  }
  e.by_first = std::move(by_first);
  e.indexed = true;
  return true;
}

BeliefBase::Entry& BeliefBase::entry(const Key& key) {
  Entry& e = index_[key];
  if (!e.all) {  // a new key: maybe of a new namespace
    e.all = std::make_shared<std::vector<BeliefPtr>>();
    if (teamd::has_namespace(key.functor)) [[unlikely]] {
      const AtomId ns = namespace_of(key.functor);
      if (!has_namespace(ns)) namespaces_.push_back(ns);
    }
  }
  return e;
}

namespace {

std::uint32_t java_hash(std::string_view text) {
  std::uint32_t h = 0;
  for (const unsigned char c : text) h = 31 * h + c;
  return h;
}

std::uint32_t java_predicate_bucket(AtomId ns, AtomId qualified_functor, std::uint32_t arity,
                                    bool negated) {
  std::uint32_t ns_hash = java_hash("default");
  if (ns != atoms::default_ns) ns_hash += java_hash(atom_name(ns));
  std::string functor = negated ? "~" : "";
  functor += atom_name(local_name(qualified_functor));
  std::uint32_t t = 31u * arity * ns_hash;
  t = 31u * t + java_hash(functor);
  return ((t ^ (t >> 16)) & 0x7fffffffu) & 15u;
}

}  // namespace

std::vector<AtomId> BeliefBase::namespaces() const { return java_hash_order(namespaces_); }

bool BeliefBase::has_namespace(AtomId ns) const {
  return std::find(namespaces_.begin(), namespaces_.end(), ns) != namespaces_.end();
}

BeliefSnapshot BeliefBase::candidates_in_any_namespace(const Term& local, AtomId only) const {
  auto out = std::make_shared<std::vector<BeliefPtr>>();
  for (const AtomId ns : namespaces()) {
    if (only != atoms::nil && ns != only) continue;
    if (local.is_literal()) {
      const Key key{qualified(ns, local.functor()), static_cast<std::uint32_t>(local.arity()),
                    local.negated()};
      if (auto it = index_.find(key); it != index_.end())
        out->insert(out->end(), it->second.all->begin(), it->second.all->end());
      continue;
    }
    // ns::X: the namespace's keys in the order Jason's map of predicate indicators gives
    // (PredicateIndicator.hashCode, spread over a 16-slot ConcurrentHashMap).
    std::vector<std::pair<std::uint32_t, const Entry*>> keys;
    for (const auto& [key, e] : index_)
      if (namespace_of(key.functor) == ns)
        keys.emplace_back(java_predicate_bucket(ns, key.functor, key.arity, key.negated), &e);
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [bucket, e] : keys) out->insert(out->end(), e->all->begin(), e->all->end());
  }
  return out;
}

void BeliefBase::set_namespace_prop(AtomId ns, AtomId key, Term value) {
  for (NamespaceProp& prop : namespace_props_) {
    if (prop.ns == ns && prop.key == key) {
      prop.value = std::move(value);
      return;
    }
  }
  namespace_props_.push_back({ns, key, std::move(value)});
}

const Term* BeliefBase::namespace_prop(AtomId ns, AtomId key) const {
  for (const NamespaceProp& prop : namespace_props_)
    if (prop.ns == ns && prop.key == key) return &prop.value;
  return nullptr;
}

std::vector<AtomId> BeliefBase::namespace_prop_keys(AtomId ns) const {
  std::vector<AtomId> out;
  for (const NamespaceProp& prop : namespace_props_)
    if (prop.ns == ns) out.push_back(prop.key);
  return out;
}

std::vector<BeliefPtr>& BeliefBase::writable(Entry& e) {
  if (e.all.use_count() > 1) e.all = std::make_shared<std::vector<BeliefPtr>>(*e.all);
  return *e.all;
}

namespace {
std::vector<BeliefPtr>& writable_bucket(std::shared_ptr<std::vector<BeliefPtr>>& bucket) {
  if (!bucket) {
    bucket = std::make_shared<std::vector<BeliefPtr>>();
  } else if (bucket.use_count() > 1) {
    bucket = std::make_shared<std::vector<BeliefPtr>>(*bucket);
  }
  return *bucket;
}
}  // namespace

void BeliefBase::index_insert(Entry& e, const BeliefPtr& belief, bool front) {
  if (!e.indexed) return;
  const auto hash = first_arg_hash_of(*belief);
  if (!hash) {
    e.indexed = false;
    e.by_first.clear();
    return;
  }
  auto& bucket = writable_bucket(e.by_first[*hash]);
  if (front) {
    bucket.insert(bucket.begin(), belief);
  } else {
    bucket.push_back(belief);
  }
}

void BeliefBase::index_replace(Entry& e, const BeliefPtr& old_belief, const BeliefPtr& new_belief) {
  if (!e.indexed) return;
  auto it = e.by_first.find(*first_arg_hash_of(*old_belief));
  auto& bucket = writable_bucket(it->second);
  for (BeliefPtr& b : bucket)
    if (b == old_belief) b = new_belief;
}

void BeliefBase::index_erase(Entry& e, const BeliefPtr& belief) {
  if (!e.indexed) return;
  auto it = e.by_first.find(*first_arg_hash_of(*belief));
  auto& bucket = writable_bucket(it->second);
  for (auto b = bucket.begin(); b != bucket.end(); ++b) {
    if (*b == belief) {
      bucket.erase(b);
      break;
    }
  }
  if (bucket.empty()) e.by_first.erase(it);
}

std::optional<Term> BeliefBase::add(const Term& literal, Where where) {
  Entry& e = entry(key_of(literal));
  // A literal with free variables is always a new belief: Jason renames them apart
  // (makeVarsAnnon) when it adds it, so it equals no belief there is.
  if (BeliefPtr existing = literal_args_ground(literal) ? find_equal(e, literal) : nullptr) {
    Term merged = existing->literal.annots();
    std::vector<Term> added;
    for (const Term* c = &literal.annots(); c->is_cons(); c = &c->tail()) {
      if (contains_annot(merged, c->head())) continue;
      merged = add_annot(merged, c->head());
      added.push_back(c->head());
    }
    if (added.empty()) return std::nullopt;
    replace(e, existing,
            std::make_shared<const Belief>(
                Belief{with_annots(literal, merged), Term::atom(atoms::true_), 0}));
    Term delta;
    for (const Term& a : added) delta = add_annot(delta, a);
    return with_annots(literal, delta);
  }
  auto belief =
      std::make_shared<const Belief>(Belief{literal, Term::atom(atoms::true_), var_span(literal)});
  if (unhashable(*belief)) ++e.unhashable;
  index_insert(e, belief, where == Where::front);
  value_insert(e, belief);
  auto& beliefs = writable(e);
  if (where == Where::front) {
    beliefs.insert(beliefs.begin(), std::move(belief));
  } else {
    beliefs.push_back(std::move(belief));
  }
  ++size_;
  return literal;
}

void BeliefBase::add_rule(const Clause& rule, Where where) {
  Entry& e = entry(key_of(rule.head));
  auto belief = std::make_shared<const Belief>(Belief{rule.head, rule.body, rule.var_count});
  if (unhashable(*belief)) ++e.unhashable;
  index_insert(e, belief, where == Where::front);
  auto& beliefs = writable(e);
  if (where == Where::front) {
    beliefs.insert(beliefs.begin(), std::move(belief));
  } else {
    beliefs.push_back(std::move(belief));
  }
  ++size_;
}

void BeliefBase::replace(Entry& e, const BeliefPtr& old_belief, BeliefPtr new_belief) {
  index_replace(e, old_belief, new_belief);
  value_erase(e, old_belief);
  value_insert(e, new_belief);
  for (BeliefPtr& b : writable(e)) {
    if (b == old_belief) {
      b = std::move(new_belief);
      return;
    }
  }
}

void BeliefBase::erase(Entry& e, const BeliefPtr& belief) {
  index_erase(e, belief);
  value_erase(e, belief);
  auto& beliefs = writable(e);
  for (auto it = beliefs.begin(); it != beliefs.end(); ++it) {
    if (*it == belief) {
      beliefs.erase(it);
      break;
    }
  }
  if (unhashable(*belief)) --e.unhashable;
  --size_;
}

BeliefPtr BeliefBase::find_equal(const Entry& e, const Term& literal) const {
  if (!e.value_indexed) {
    const BeliefSnapshot scan = matching(e, first_arg_of(literal));
    if (scan->size() < value_index_threshold) {
      for (const BeliefPtr& b : *scan)
        if (!b->is_rule() && same_literal_part(b->literal, literal)) return b;
      return nullptr;
    }
    for (const BeliefPtr& b : *e.all)
      if (!b->is_rule()) e.by_value.emplace(literal_hash(b->literal), b);
    e.value_indexed = true;
  }
  auto [from, to] = e.by_value.equal_range(literal_hash(literal));
  // Of several equal (hash) candidates the first in Jason's order: there is at most one
  // equal belief, annotations being merged into it.
  for (auto it = from; it != to; ++it)
    if (same_literal_part(it->second->literal, literal)) return it->second;
  return nullptr;
}

std::size_t BeliefBase::literal_hash(const Term& literal) {
  std::size_t h = literal.arity();
  for (std::size_t i = 0; i < literal.arity(); ++i) h = h * 1000003u ^ hash_term(literal.arg(i));
  return h;
}

void BeliefBase::value_erase(const Entry& e, const BeliefPtr& belief) {
  if (!e.value_indexed || belief->is_rule()) return;
  auto [from, to] = e.by_value.equal_range(literal_hash(belief->literal));
  for (auto it = from; it != to; ++it) {
    if (it->second == belief) {
      e.by_value.erase(it);
      return;
    }
  }
}

void BeliefBase::value_insert(const Entry& e, const BeliefPtr& belief) {
  if (e.value_indexed && !belief->is_rule())
    e.by_value.emplace(literal_hash(belief->literal), belief);
}

std::optional<Term> BeliefBase::remove(const Term& literal) {
  auto it_key = index_.find(key_of(literal));
  if (it_key == index_.end()) return std::nullopt;
  Entry& e = it_key->second;
  const std::uint32_t pattern_vars = var_span(literal);
  BeliefPtr found;
  // Inline: a belief's annotations are few, so removing one allocates no list buffers.
  boost::container::small_vector<Term, 8> kept;
  boost::container::small_vector<Term, 8> removed;
  bool keep_any_source = false;
  for (const BeliefPtr& candidate : *matching(e, first_arg_of(literal))) {
    const Belief& b = *candidate;
    if (b.is_rule()) continue;
    Bindings env;
    const std::uint32_t belief_offset = env.allocate(pattern_vars + b.var_count);
    if (!unify(literal, 0, b.literal, belief_offset + pattern_vars, env)) continue;
    // Remove the pattern's annotations (as instantiated) from the belief.
    const Term removed_annots = resolve(literal.annots(), 0, env);
    kept.clear();
    removed.clear();
    keep_any_source = false;
    for (const Term* c = &b.literal.annots(); c->is_cons(); c = &c->tail()) {
      if (contains_annot(removed_annots, c->head())) {
        removed.push_back(c->head());
      } else {
        kept.push_back(c->head());
        if (c->head().is_structure() && c->head().functor() == atoms::source)
          keep_any_source = true;
      }
    }
    if (removed.empty()) continue;
    found = candidate;
    break;
  }
  // (The snapshot scanned is released by now: changing the key copies nothing for it.)
  if (!found) return std::nullopt;
  Term removed_literal = with_annots(found->literal, annot_list({removed.data(), removed.size()}));
  if (!keep_any_source) {
    erase(e, found);
  } else {
    replace(e, found,
            std::make_shared<const Belief>(
                Belief{with_annots(found->literal, annot_list({kept.data(), kept.size()})),
                       found->body, found->var_count}));
  }
  return removed_literal;
}

std::vector<Term> BeliefBase::abolish(const Term& pattern) {
  std::vector<Term> removed;
  auto it_key = index_.find(key_of(pattern));
  if (it_key == index_.end()) {
    if (is_ns_term(pattern) && pattern.arg(0).is_var() && pattern.arg(1).is_literal())
        [[unlikely]] {
      for (const AtomId ns : namespaces()) {  // _::b(X): in every namespace but the local ones
        if (atom_name(ns)[0] == '#') continue;
        for (Term& gone : abolish(in_namespace(Term::atom(ns), pattern.arg(1))))
          removed.push_back(std::move(gone));
      }
    }
    return removed;
  }
  Entry& e = it_key->second;
  e.indexed = false;  // rebuilt on the next look-up
  e.by_first.clear();
  e.value_indexed = false;
  e.by_value.clear();
  auto& beliefs = writable(e);
  const std::uint32_t pattern_vars = var_span(pattern);
  for (auto it = beliefs.begin(); it != beliefs.end();) {
    Bindings env;
    env.allocate(pattern_vars + (*it)->var_count);
    if (!(*it)->is_rule() && unify(pattern, 0, (*it)->literal, pattern_vars, env)) {
      removed.push_back((*it)->literal);
      if (unhashable(**it)) --e.unhashable;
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
  for (const auto& [key, e] : index_) out.insert(out.end(), e.all->begin(), e.all->end());
  return out;
}

}  // namespace teamd
