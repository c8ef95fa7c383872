// Unification over structure-shared terms: an explicit work stack (deep and long terms
// cost no C++ stack), bindings trailed so that a failed attempt is undone to its mark.
#include "logic/unify.h"

#include <atomic>
#include <boost/container/small_vector.hpp>
#include <vector>

#include "logic/arith.h"
#include "terms/annotated_var.h"
#include "terms/collection.h"
#include "terms/namespace.h"
#include "terms/plan_term.h"

namespace teamd {

// Set by the atom table (terms/atom.cpp) once a qualified atom exists: a program without
// namespaces pays one load per binding, not an atom-table look-up.
extern std::atomic<bool> qualified_atoms_exist;

namespace {

struct Pair {
  const Term* a;
  std::uint32_t ao;
  const Term* b;
  std::uint32_t bo;
};

bool unify_annots(const Term& pattern_annots, std::uint32_t po, const Term& target_annots,
                  std::uint32_t to, Bindings& env);

bool unify_loop(const Term& p, std::uint32_t po, const Term& t, std::uint32_t to, Bindings& env,
                bool with_annots);

// X[a] (or ~X) against a term that is not one (Jason's Unifier): with X bound, its value
// with the annotations added unifies with the other; with X free, the annotations of the
// pattern must be a subset of the target's, and X takes the other literal without its
// annotations (and without the ~ of ~X, which only matches a negated literal).
bool unify_annotated_var(const Term& a, std::uint32_t ao, const Term& b, std::uint32_t bo,
                         Bindings& env, bool with_annots) {
  const bool a_is_var = is_annotated_var(a);
  const Term& avar = a_is_var ? a : b;
  const std::uint32_t vo = a_is_var ? ao : bo;
  const Term& other = a_is_var ? b : a;
  const std::uint32_t oo = a_is_var ? bo : ao;
  auto inner = env.deref(avar.arg(0), vo);
  if (!inner.term->is_var()) {
    Term value = instantiate(avar, vo, env);
    return a_is_var ? unify_loop(value, 0, other, oo, env, with_annots)
                    : unify_loop(other, oo, value, 0, env, with_annots);
  }
  const std::uint32_t slot = inner.offset + inner.term->var_index();
  if (!other.is_literal()) {
    if (avar.negated()) return false;
    env.bind(slot, other, oo);
    return true;
  }
  if (avar.negated() && !other.negated()) return false;
  if (!avar.has_annots()) {  // ~X: Jason's negated variable takes the literal whole, positive
    env.bind(slot,
             avar.negated() ? Term::structure(other.functor(), other.args(), other.annots(), false)
                            : other,
             oo);
    return true;
  }
  // `Label = Name[H|T]` (the annotated variable second, with a tail): Jason's subset test
  // puts what the first has beyond H into T, which is the subset test the other way round.
  bool open_tail = false;
  if (!a_is_var) {
    Term tail;
    list_items(avar.annots(), &tail);
    open_tail = tail.is_var();
  }
  if (with_annots && (a_is_var || open_tail)) {
    if (avar.has_annots() && !unify_annots(avar.annots(), vo, other.annots(), oo, env))
      return false;
  } else if (with_annots && other.has_annots()) {
    if (!unify_annots(other.annots(), oo, avar.annots(), vo, env)) return false;
  }
  env.bind(
      slot,
      Term::structure(other.functor(), other.args(), Term(), other.negated() && !avar.negated()),
      oo);
  return true;
}

// A plain variable is in the default namespace: it takes no literal of another (Jason's
// Unifier.bind; NS::X takes it without its namespace).
inline bool in_other_namespace(const Term& value) {
  return qualified_atoms_exist.load(std::memory_order_relaxed) && value.is_literal() &&
         has_namespace(value.functor());
}

// NS::L (a namespace or literal part still a variable) against a literal: NS takes the
// literal's namespace (`default` for none) and L the literal in the default namespace, as
// Jason's unifier unifies namespaces and then the literals.
bool unify_ns_term(const Term& a, std::uint32_t ao, const Term& b, std::uint32_t bo, Bindings& env,
                   bool with_annots) {
  const bool a_is_ns = is_ns_term(a);
  const Term& ns_term = a_is_ns ? a : b;
  const std::uint32_t no = a_is_ns ? ao : bo;
  const Term& other = a_is_ns ? b : a;
  const std::uint32_t oo = a_is_ns ? bo : ao;
  if (is_ns_term(other) || !other.is_literal()) return false;
  const Term ns = literal_namespace(other);
  // A local namespace (#Nname) is no variable's value (Jason's Unifier.bind).
  if (atom_name(ns.atom_id())[0] == '#' && env.deref(ns_term.arg(0), no).term->is_var())
    return false;
  if (!unify_loop(ns_term.arg(0), no, ns, 0, env, false)) return false;
  const Term local = in_namespace(Term::atom(atoms::default_ns), other);
  return a_is_ns ? unify_loop(ns_term.arg(1), no, local, oo, env, with_annots)
                 : unify_loop(local, oo, ns_term.arg(1), no, env, with_annots);
}

// Beyond this nesting plain_match gives up, and the general loop (its own work stack)
// takes the pair: the C++ stack stays bounded for terms of any depth.
constexpr int plain_depth_limit = 32;

enum class Plain { equal, differ, too_deep };

// Unification of two plain terms (ground, no expressions): a comparison, binding nothing,
// without the work stack, dereferencing and arithmetic checks of the general loop.
Plain plain_match(const Term& a, const Term& b, Bindings& env, bool with_annots, int depth) {
  for (const Term *x = &a, *y = &b;;) {
    if (depth > plain_depth_limit) return Plain::too_deep;
    if (x->same_as(*y) && !x->is_number()) return Plain::equal;  // a node equals itself
    if (x->is_literal() && y->is_literal()) {
      if ((x->functor() != y->functor() && !plan_functors_alias(x->functor(), y->functor())) ||
          x->arity() != y->arity() || x->negated() != y->negated())
        return Plain::differ;
      if (with_annots && x->has_annots() && !unify_annots(x->annots(), 0, y->annots(), 0, env))
        return Plain::differ;
      const auto xs = x->args();
      if (xs.empty()) return Plain::equal;
      const auto ys = y->args();
      for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        if (Plain r = plain_match(xs[i], ys[i], env, with_annots, depth + 1); r != Plain::equal)
          return r;
      x = &xs.back();
      y = &ys.back();
      ++depth;
      continue;
    }
    if (x->kind() != y->kind()) return Plain::differ;
    switch (x->kind()) {
      case TermKind::number:
        return x->number_value() == y->number_value() ? Plain::equal : Plain::differ;
      case TermKind::string:
        return x->string_value() == y->string_value() ? Plain::equal : Plain::differ;
      case TermKind::object:
        return collections_equal(*x, *y) ? Plain::equal : Plain::differ;
      case TermKind::cons:
        if (Plain r = plain_match(x->head(), y->head(), env, with_annots, depth + 1);
            r != Plain::equal)
          return r;
        x = &x->tail();
        y = &y->tail();
        ++depth;
        continue;
      default:
        return Plain::differ;
    }
  }
}

bool unify_loop(const Term& p, std::uint32_t po, const Term& t, std::uint32_t to, Bindings& env,
                bool with_annots) {
  boost::container::small_vector<Pair, 16> work;
  // Values of evaluated arithmetic: numbers, so nothing pushed refers into them.
  Term evaluated_a, evaluated_b;
  bool deep = false;  // plain_match found the terms too deep: the loop alone goes on
  Pair w{&p, po, &t, to};
  for (;;) {
    auto da = env.deref(*w.a, w.ao);
    auto db = env.deref(*w.b, w.bo);
    // Arithmetic is evaluated before it is unified (as Jason's unifier does).
    if (is_arithmetic_expr(*da.term)) [[unlikely]] {
      if (auto v = evaluate(*da.term, da.offset, env); v.ok()) {
        evaluated_a = Term::number(*v);
        da = {&evaluated_a, 0};
      }
    }
    if (is_arithmetic_expr(*db.term)) [[unlikely]] {
      if (auto v = evaluate(*db.term, db.offset, env); v.ok()) {
        evaluated_b = Term::number(*v);
        db = {&evaluated_b, 0};
      }
    }
    const Term& a = *da.term;
    const Term& b = *db.term;
    bool matched = true;
    if (a.is_var()) {
      const std::uint32_t sa = da.offset + a.var_index();
      if (b.is_var()) {
        if (db.offset + b.var_index() != sa) env.bind(sa, b, db.offset);
      } else {
        if (in_other_namespace(b)) [[unlikely]]
          return false;
        env.bind(sa, b, db.offset);
      }
    } else if (b.is_var()) {
      if (in_other_namespace(a)) [[unlikely]]
        return false;
      env.bind(db.offset + b.var_index(), a, da.offset);
    } else if (!deep && a.is_plain() && b.is_plain()) {
      const Plain r = plain_match(a, b, env, with_annots, 0);
      if (r == Plain::differ) return false;
      if (r == Plain::too_deep) {
        deep = true;  // this pair again, by the loop
        w = {&a, da.offset, &b, db.offset};
        continue;
      }
    } else if (a.is_literal() && b.is_literal()) {
      if ((a.functor() != b.functor() && !plan_functors_alias(a.functor(), b.functor())) ||
          a.arity() != b.arity() || a.negated() != b.negated()) {
        if (!is_annotated_var(a) && !is_annotated_var(b)) {
          if (!is_ns_term(a) && !is_ns_term(b)) return false;
          if (!unify_ns_term(a, da.offset, b, db.offset, env, with_annots)) return false;
        } else if (!unify_annotated_var(a, da.offset, b, db.offset, env, with_annots)) {
          return false;
        }
        if (work.empty()) return true;
        w = work.back();
        work.pop_back();
        continue;
      }
      if (with_annots && a.has_annots() &&
          !unify_annots(a.annots(), da.offset, b.annots(), db.offset, env))
        return false;
      auto xs = a.args();
      if (!xs.empty()) {
        auto ys = b.args();
        for (std::size_t i = xs.size(); i-- > 1;)
          work.push_back({&xs[i], da.offset, &ys[i], db.offset});
        w = {&xs[0], da.offset, &ys[0], db.offset};
        continue;
      }
    } else if (a.kind() != b.kind()) {
      if (!is_annotated_var(a) && !is_annotated_var(b)) return false;
      if (!unify_annotated_var(a, da.offset, b, db.offset, env, with_annots)) return false;
    } else {
      switch (a.kind()) {
        case TermKind::number:
          matched = a.number_value() == b.number_value();
          break;
        case TermKind::string:
          matched = a.string_value() == b.string_value();
          break;
        case TermKind::object:
          matched = collections_equal(a, b);
          break;
        case TermKind::cons:
          work.push_back({&a.tail(), da.offset, &b.tail(), db.offset});
          w = {&a.head(), da.offset, &b.head(), db.offset};
          continue;
        case TermKind::expr: {
          if (a.op() != b.op() || a.function() != b.function()) return false;
          auto xs = a.operands();
          auto ys = b.operands();
          if (xs.size() != ys.size()) return false;
          for (std::size_t i = xs.size(); i-- > 0;)
            work.push_back({&xs[i], da.offset, &ys[i], db.offset});
          break;
        }
        default:
          matched = false;
      }
      if (!matched) return false;
    }
    if (work.empty()) return true;
    w = work.back();
    work.pop_back();
  }
}

// Each annotation of the pattern must unify with some annotation of the target (the
// first that does: Jason's greedy rule, Pred.hasSubsetAnnot). One that none matches goes
// into the target's variable tail when it has one (t[a] = t[b|V] binds V = [a]). A
// variable tail of the pattern's list takes the target's annotations that were not
// matched, followed by the target's tail. Both are built with `instantiate`, so that free
// variables in them stay the target's.
bool unify_annots(const Term& pattern_annots, std::uint32_t po, const Term& target_annots,
                  std::uint32_t to, Bindings& env) {
  auto target = env.deref(target_annots, to);
  // Inline buffers: a literal's annotations are few ([source(S)] mostly), so matching them
  // allocates nothing (this ran on every trigger, belief and message: 6 allocations a hop).
  boost::container::small_vector<std::pair<const Term*, std::uint32_t>, 8> candidates;
  auto c = target;
  for (; c.term->is_cons(); c = env.deref(c.term->tail(), c.offset))
    candidates.emplace_back(&c.term->head(), c.offset);
  const bool target_has_tail = c.term->is_var();
  const std::uint32_t target_tail_slot = target_has_tail ? c.offset + c.term->var_index() : 0;
  boost::container::small_vector<bool, 8> used(candidates.size(), false);
  boost::container::small_vector<Term, 4> added_to_target;
  auto cursor = env.deref(pattern_annots, po);
  for (; cursor.term->is_cons(); cursor = env.deref(cursor.term->tail(), cursor.offset)) {
    bool matched = false;
    for (std::size_t i = 0; i < candidates.size() && !matched; ++i) {
      if (used[i]) continue;
      if (unify(cursor.term->head(), cursor.offset, *candidates[i].first, candidates[i].second,
                env)) {
        used[i] = matched = true;
      }
    }
    if (!matched) {
      if (!target_has_tail) return false;
      added_to_target.push_back(instantiate(cursor.term->head(), cursor.offset, env));
    }
  }
  if (!added_to_target.empty())
    env.bind(target_tail_slot,
             Term::list(std::span<const Term>(added_to_target.data(), added_to_target.size())), 0);
  if (cursor.term->is_var()) {
    boost::container::small_vector<Term, 8> rest;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (!used[i]) rest.push_back(instantiate(*candidates[i].first, candidates[i].second, env));
    Term tail = target_has_tail ? instantiate(*c.term, c.offset, env) : Term::nil();
    env.bind(cursor.offset + cursor.term->var_index(),
             Term::list(std::span<const Term>(rest.data(), rest.size()), std::move(tail)), 0);
  }
  return true;
}

bool unify_with_undo(const Term& p, std::uint32_t po, const Term& t, std::uint32_t to,
                     Bindings& env, bool with_annots) {
  const Bindings::Mark mark = env.mark();
  if (unify_loop(p, po, t, to, env, with_annots)) return true;
  env.undo(mark);
  return false;
}

}  // namespace

bool unify(const Term& pattern, std::uint32_t pattern_offset, const Term& target,
           std::uint32_t target_offset, Bindings& env) {
  return unify_with_undo(pattern, pattern_offset, target, target_offset, env, true);
}

bool unify_no_annots(const Term& pattern, std::uint32_t pattern_offset, const Term& target,
                     std::uint32_t target_offset, Bindings& env) {
  return unify_with_undo(pattern, pattern_offset, target, target_offset, env, false);
}

bool equal_under(const Term& a_in, std::uint32_t ao_in, const Term& b_in, std::uint32_t bo_in,
                 const Bindings& env) {
  auto da = env.deref(a_in, ao_in);
  auto db = env.deref(b_in, bo_in);
  for (;;) {
    const Term& a = *da.term;
    const Term& b = *db.term;
    if (a.is_var() || b.is_var()) {
      return a.is_var() && b.is_var() && da.offset + a.var_index() == db.offset + b.var_index();
    }
    if (a.is_literal() && b.is_literal()) {
      if ((a.functor() != b.functor() && !plan_functors_alias(a.functor(), b.functor())) ||
          a.arity() != b.arity() || a.negated() != b.negated())
        return false;
      for (std::size_t i = 0; i < a.arity(); ++i)
        if (!equal_under(a.args()[i], da.offset, b.args()[i], db.offset, env)) return false;
      if (!a.has_annots() && !b.has_annots()) return true;
      // Annotations compare as sets.
      auto subset = [&](const Term& xs, std::uint32_t xo, const Term& ys, std::uint32_t yo) {
        for (auto x = env.deref(xs, xo); x.term->is_cons();
             x = env.deref(x.term->tail(), x.offset)) {
          bool found = false;
          for (auto y = env.deref(ys, yo); !found && y.term->is_cons();
               y = env.deref(y.term->tail(), y.offset))
            found = equal_under(x.term->head(), x.offset, y.term->head(), y.offset, env);
          if (!found) return false;
        }
        return true;
      };
      return subset(a.annots(), da.offset, b.annots(), db.offset) &&
             subset(b.annots(), db.offset, a.annots(), da.offset);
    }
    if (a.kind() != b.kind()) return false;
    switch (a.kind()) {
      case TermKind::number:
        return a.number_value() == b.number_value();
      case TermKind::string:
        return a.string_value() == b.string_value();
      case TermKind::object:
        return collections_equal(a, b);
      case TermKind::cons:
        if (!equal_under(a.head(), da.offset, b.head(), db.offset, env)) return false;
        da = env.deref(a.tail(), da.offset);
        db = env.deref(b.tail(), db.offset);
        continue;
      case TermKind::expr: {
        if (a.op() != b.op() || a.function() != b.function()) return false;
        for (std::size_t i = 0; i < a.operands().size(); ++i)
          if (!equal_under(a.operands()[i], da.offset, b.operands()[i], db.offset, env))
            return false;
        return true;
      }
      default:
        return false;
    }
  }
}

}  // namespace teamd
