// Slots, trail, dereferencing and resolution of terms out of a Bindings.
#include "logic/bindings.h"

#include <algorithm>
#include <boost/container/small_vector.hpp>

#include "logic/arith.h"
#include "terms/annotated_var.h"
#include "terms/namespace.h"

namespace teamd {

std::uint32_t Bindings::allocate(std::uint32_t count) {
  const auto base = static_cast<std::uint32_t>(slots_.size());
  slots_.resize(slots_.size() + count);
  return base;
}

void Bindings::undo(Mark m) {
  while (trail_.size() > m.trail) {
    Slot& s = slots_[trail_.back()];
    s.bound = false;
    s.value = Term();
    trail_.pop_back();
  }
  if (slots_.size() > m.slots) slots_.resize(m.slots);
}

namespace {

// Arguments being built: most literals have few, which then need no allocation.
using Args = boost::container::small_vector<Term, 8>;

// Maps slots of free variables to their new canonical indices.
class Renamer {
 public:
  explicit Renamer(bool absolute = false) : absolute_(absolute) {}
  Term rename(std::uint32_t slot, AtomId name) {
    if (absolute_) return Term::var(slot, name);
    for (const auto& [s, index] : seen_)
      if (s == slot) return Term::var(index, name);
    const auto index = static_cast<std::uint32_t>(seen_.size());
    seen_.emplace_back(slot, index);
    return Term::var(index, name);
  }
  std::uint32_t count() const { return static_cast<std::uint32_t>(seen_.size()); }

 private:
  std::vector<std::pair<std::uint32_t, std::uint32_t>> seen_;
  bool absolute_;
};

class Resolver {
 public:
  Resolver(const Bindings& env, bool evaluate_exprs, bool absolute = false)
      : env_(env), evaluate_(evaluate_exprs), renamer_(absolute) {}

  Term run(const Term& t_in, std::uint32_t offset_in) {
    auto [t, offset] = env_.deref(t_in, offset_in);
    switch (t->kind()) {
      case TermKind::var:
        // A variable bound to a free one keeps its own name, as Jason prints it (X = Y;
        // .print(X) shows X, not Y): only the identity is the other variable's.
        return renamer_.rename(offset + t->var_index(),
                               t_in.is_var() ? t_in.var_name() : t->var_name());
      case TermKind::atom:
      case TermKind::number:
      case TermKind::string:
      case TermKind::object:  // a collection is itself (Jason's capply returns it)
        return *t;
      case TermKind::structure: {
        if (t->is_plain() || (!evaluate_ && t->is_ground())) return *t;
        const Term& literal = *t;  // stays valid: resolving never allocates slots
        if (literal.functor() == avar_functor) [[unlikely]]
          return run_annotated_var(literal, offset);
        Args args;
        for (const Term& a : literal.args()) args.push_back(run(a, offset));
        Term annots = literal.has_annots() ? run(literal.annots(), offset) : Term();
        if (literal.functor() == atoms::ns_functor) [[unlikely]]  // NS::b with NS bound: ns::b
          return normalise_ns_term(Term::structure_moving(
              literal.functor(), {args.data(), args.size()}, std::move(annots), literal.negated()));
        return Term::structure_moving(literal.functor(), {args.data(), args.size()},
                                      std::move(annots), literal.negated());
      }
      case TermKind::cons:
        return run_list(*t, offset);
      case TermKind::expr: {
        const Term& copy = *t;  // stays valid: evaluating never allocates slots
        if (evaluate_ && is_arithmetic_expr(copy)) {
          if (auto value = evaluate(copy, offset, env_); value.ok()) return Term::number(*value);
        }
        if (copy.is_ground() && !evaluate_) return copy;
        std::vector<Term> operands;
        for (const Term& o : copy.operands()) operands.push_back(run(o, offset));
        return Term::expr(copy.op(), std::move(operands), copy.function());
      }
    }
    return *t;
  }

  std::uint32_t free_count() const { return renamer_.count(); }

 private:
  // X[a] and ~X: with X bound to a literal, the literal with the annotations added (and
  // negated for ~X), as Jason's VarTerm.capply; otherwise the variable with its annotations.
  Term run_annotated_var(const Term& avar, std::uint32_t offset) {
    Term value = run(avar.arg(0), offset);
    Term annots = avar.has_annots() ? run(avar.annots(), offset) : Term();
    if (value.is_literal() && !is_annotated_var(value)) {
      Term merged = value.annots();
      if (merged.is_nil()) {
        merged = annots;
      } else {
        Term tail;
        for (const Term& a : list_items(annots, &tail)) merged = add_annot(merged, a);
      }
      return Term::structure(value.functor(), value.args(), std::move(merged),
                             value.negated() || avar.negated());
    }
    if (!value.is_var()) return value;
    return Term::structure(avar_functor, std::span<const Term>(&value, 1), std::move(annots),
                           avar.negated());
  }

  // Lists resolve along their spine iteratively, so long lists cost no stack.
  Term run_list(const Term& list, std::uint32_t offset) {
    if (list.is_plain() || (!evaluate_ && list.is_ground())) return list;
    std::vector<Term> heads;
    const Term* cursor = &list;
    std::uint32_t off = offset;
    Term tail;
    for (;;) {
      auto d = env_.deref(*cursor, off);
      if (!d.term->is_cons()) {
        tail = run(*d.term, d.offset);
        break;
      }
      if (d.term->is_plain()) {
        tail = *d.term;
        break;
      }
      heads.push_back(run(d.term->head(), d.offset));
      cursor = &d.term->tail();
      off = d.offset;
    }
    return Term::list(heads, std::move(tail));
  }

  const Bindings& env_;
  bool evaluate_;
  Renamer renamer_;
};

void max_var(const Term& t, std::uint32_t& span) {
  if (t.is_ground()) return;
  switch (t.kind()) {
    case TermKind::var:
      span = std::max(span, t.var_index() + 1);
      return;
    case TermKind::structure:
      for (const Term& a : t.args()) max_var(a, span);
      max_var(t.annots(), span);
      return;
    case TermKind::cons:
      for (const Term* c = &t;; c = &c->tail()) {
        if (!c->is_cons()) {
          max_var(*c, span);
          return;
        }
        max_var(c->head(), span);
      }
    case TermKind::expr:
      for (const Term& o : t.operands()) max_var(o, span);
      return;
    default:
      return;
  }
}

}  // namespace

Term resolve(const Term& t, std::uint32_t offset, const Bindings& env, std::uint32_t* free_count) {
  Resolver r(env, true);
  Term out = r.run(t, offset);
  if (free_count) *free_count = r.free_count();
  return out;
}

Term resolve_keep_exprs(const Term& t, std::uint32_t offset, const Bindings& env,
                        std::uint32_t* free_count) {
  Resolver r(env, false);
  Term out = r.run(t, offset);
  if (free_count) *free_count = r.free_count();
  return out;
}

Term resolve_with_annots(const Term& literal_in, std::uint32_t offset_in, const Bindings& env,
                         const Term& annots) {
  auto [literal, offset] = env.deref(literal_in, offset_in);
  if (!literal->is_literal()) return resolve(*literal, offset, env);
  if (literal->functor() == atoms::ns_functor) [[unlikely]] {  // NS::g: ns::g, then the annotations
    Term resolved = resolve(*literal, offset, env);
    if (!resolved.is_literal() || is_ns_term(resolved)) return resolved;
    Term merged = resolved.annots();
    for (const Term& a : list_items(annots)) merged = add_annot(merged, a);
    return Term::structure(resolved.functor(), resolved.args(), std::move(merged),
                           resolved.negated());
  }
  Resolver r(env, true);
  Args args;
  for (const Term& a : literal->args()) args.push_back(r.run(a, offset));
  return Term::structure_moving(literal->functor(), {args.data(), args.size()}, annots,
                                literal->negated());
}

Term instantiate(const Term& t, std::uint32_t offset, const Bindings& env) {
  Resolver r(env, true, true);
  return r.run(t, offset);
}

std::uint32_t var_span(const Term& t) {
  std::uint32_t span = 0;
  max_var(t, span);
  return span;
}

}  // namespace teamd
