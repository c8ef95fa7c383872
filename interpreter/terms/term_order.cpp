// Standard order and structural equality of terms, iterative over list spines so that
// long lists cost no C++ stack.
#include "terms/term_order.h"

#include <functional>
#include <span>
#include <string>

#include "terms/collection.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

bool annots_subset(const Term& a, const Term& b) {
  for (const Term* x = &a; x->is_cons(); x = &x->tail()) {
    bool found = false;
    for (const Term* y = &b; y->is_cons() && !found; y = &y->tail())
      found = equal_terms(x->head(), y->head());
    if (!found) return false;
  }
  return true;
}

// Jason 3's compareTo, class by class (NumberTermImpl, StringTermImpl, ListTermImpl,
// Atom, VarTerm, UnnamedVar), flattened over teamd's term kinds: numbers < strings <
// lists < literals < named variables < unnamed variables.
// Sets, queues and maps (Jason: after numbers, strings and literals) come after literals.
enum Rank {
  number = 0,
  string = 1,
  list = 2,
  literal = 3,
  collection = 4,
  named_var = 5,
  unnamed_var = 6
};

bool is_unnamed(const Term& v) {
  return v.var_name() == atoms::anonymous || v.var_name() == atoms::nil;
}

Rank rank(const Term& t) {
  switch (t.kind()) {
    case TermKind::number:
      return number;
    case TermKind::string:
      return string;
    case TermKind::cons:
      return list;
    case TermKind::var:
      return is_unnamed(t) ? unnamed_var : named_var;
    case TermKind::atom:
      return t.is_nil() ? list : literal;
    case TermKind::object:
      return collection;
    default:
      return literal;  // structures and unevaluated expressions
  }
}

int sign(int c) { return c < 0 ? -1 : (c > 0 ? 1 : 0); }
int three_way(double a, double b) { return a < b ? -1 : (a > b ? 1 : 0); }

// Functor text, arguments of a literal or an expression printed as a structure.
std::string_view functor_text(const Term& t) {
  if (t.is_expr()) return t.op() == Op::call ? atom_name(t.function()) : op_text(t.op());
  return atom_name(t.functor());
}
std::span<const Term> arguments(const Term& t) { return t.is_expr() ? t.operands() : t.args(); }

int compare_literals(const Term& a, const Term& b) {
  if (const int c = functor_text(a).compare(functor_text(b)); c != 0) return sign(c);
  if (a.negated() != b.negated()) return a.negated() ? 1 : -1;
  const auto xs = arguments(a);
  const auto ys = arguments(b);
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
    if (const int c = compare_terms(xs[i], ys[i]); c != 0) return c;
  if (xs.size() != ys.size()) return xs.size() < ys.size() ? -1 : 1;
  const bool a_has = a.has_annots(), b_has = b.has_annots();
  if (!a_has || !b_has) return a_has == b_has ? 0 : (a_has ? 1 : -1);
  const Term* x = &a.annots();
  const Term* y = &b.annots();
  for (; x->is_cons() && y->is_cons(); x = &x->tail(), y = &y->tail())
    if (const int c = compare_terms(x->head(), y->head()); c != 0) return c;
  if (x->is_cons() != y->is_cons()) return x->is_cons() ? 1 : -1;
  return 0;
}

}  // namespace

int compare_terms(const Term& a_in, const Term& b_in) {
  const Term* a = &a_in;
  const Term* b = &b_in;
  for (;;) {
    const Rank ra = rank(*a), rb = rank(*b);
    if (ra != rb) return ra < rb ? -1 : 1;
    switch (ra) {
      case number:
        return three_way(a->number_value(), b->number_value());
      case string:  // Java compares the printed forms, quotes included
        return sign(to_string(*a).compare(to_string(*b)));
      case named_var:
        return sign(atom_name(a->var_name()).compare(atom_name(b->var_name())));
      case unnamed_var:
        return three_way(a->var_index(), b->var_index());
      case literal:
        return compare_literals(*a, *b);
      case collection:
        return compare_collections(*a, *b);
      case list:
        // '.'/2 cells and '[]'/0: arguments pairwise, then arity.
        if (a->is_nil() || b->is_nil())
          return a->is_nil() == b->is_nil() ? 0 : (a->is_nil() ? -1 : 1);
        if (const int c = compare_terms(a->head(), b->head()); c != 0) return c;
        a = &a->tail();
        b = &b->tail();
        continue;
    }
  }
}

bool equal_terms(const Term& a_in, const Term& b_in) {
  const Term* a = &a_in;
  const Term* b = &b_in;
  for (;;) {
    if (a->same_as(*b)) return true;
    if (a->kind() != b->kind()) return false;
    switch (a->kind()) {
      case TermKind::atom:
        return a->atom_id() == b->atom_id();
      case TermKind::var:
        return a->var_index() == b->var_index();
      case TermKind::number:
        return a->number_value() == b->number_value();
      case TermKind::string:
        return a->string_value() == b->string_value();
      case TermKind::object:
        return collections_equal(*a, *b);
      case TermKind::cons:
        if (!equal_terms(a->head(), b->head())) return false;
        a = &a->tail();
        b = &b->tail();
        continue;
      case TermKind::expr: {
        if (a->op() != b->op() || a->function() != b->function()) return false;
        auto xs = a->operands(), ys = b->operands();
        if (xs.size() != ys.size()) return false;
        for (std::size_t i = 0; i < xs.size(); ++i)
          if (!equal_terms(xs[i], ys[i])) return false;
        return true;
      }
      case TermKind::structure: {
        if (a->functor() != b->functor() || a->arity() != b->arity() ||
            a->negated() != b->negated())
          return false;
        auto xs = a->args(), ys = b->args();
        for (std::size_t i = 0; i < xs.size(); ++i)
          if (!equal_terms(xs[i], ys[i])) return false;
        return annots_subset(a->annots(), b->annots()) && annots_subset(b->annots(), a->annots());
      }
    }
    return false;
  }
}

std::size_t hash_term(const Term& t) {
  // The golden-ratio constant of the size_t in use (32 bits on armhf and armel).
  constexpr std::size_t golden =
      sizeof(std::size_t) == 8 ? std::size_t(0x9e3779b97f4a7c15ULL) : 0x9e3779b9U;
  auto mix = [](std::size_t h, std::size_t v) { return h ^ (v + golden + (h << 6) + (h >> 2)); };
  switch (t.kind()) {
    case TermKind::atom:
      return mix(1, t.atom_id());
    case TermKind::var:
      return mix(2, t.var_index());
    case TermKind::number: {
      const double d = t.number_value();
      return mix(3, std::hash<double>{}(d == 0 ? 0.0 : d));
    }
    case TermKind::string:
      return mix(4, std::hash<std::string_view>{}(t.string_value()));
    case TermKind::object:
      return mix(9, 0);  // equal sets hash alike
    case TermKind::cons: {
      std::size_t h = 5;
      const Term* c = &t;
      for (; c->is_cons(); c = &c->tail()) h = mix(h, hash_term(c->head()));
      return mix(h, hash_term(*c));
    }
    case TermKind::expr: {
      std::size_t h = mix(6, static_cast<std::size_t>(t.op()));
      for (const Term& o : t.operands()) h = mix(h, hash_term(o));
      return h;
    }
    case TermKind::structure: {
      std::size_t h = mix(t.negated() ? 8 : 7, t.functor());
      for (const Term& a : t.args()) h = mix(h, hash_term(a));
      return h;
    }
  }
  return 0;
}

}  // namespace teamd
