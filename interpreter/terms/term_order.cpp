// Standard order and structural equality of terms, iterative over list spines so that
// long lists cost no C++ stack.
#include "terms/term_order.h"

#include <functional>

namespace teamd {
namespace {

int rank(const Term& t) {
  switch (t.kind()) {
    case TermKind::var: return 0;
    case TermKind::number: return 1;
    case TermKind::string: return 2;
    default: return 3;
  }
}

// Arity and functor text of a term seen as a structure (lists are '.'/2 as in Jason).
std::size_t struct_arity(const Term& t) {
  if (t.is_cons()) return 2;
  if (t.is_expr()) return t.operands().size();
  return t.arity();
}

std::string_view struct_name(const Term& t) {
  if (t.is_cons()) return ".";
  if (t.is_expr()) return t.op() == Op::call ? atom_name(t.function()) : op_text(t.op());
  return atom_name(t.functor());
}

const Term& struct_arg(const Term& t, std::size_t i) {
  if (t.is_cons()) return i == 0 ? t.head() : t.tail();
  if (t.is_expr()) return t.operands()[i];
  return t.args()[i];
}

int three_way(double a, double b) { return a < b ? -1 : (a > b ? 1 : 0); }

bool annots_subset(const Term& a, const Term& b) {
  for (const Term* x = &a; x->is_cons(); x = &x->tail()) {
    bool found = false;
    for (const Term* y = &b; y->is_cons() && !found; y = &y->tail())
      found = equal_terms(x->head(), y->head());
    if (!found) return false;
  }
  return true;
}

}  // namespace

int compare_terms(const Term& a_in, const Term& b_in) {
  const Term* a = &a_in;
  const Term* b = &b_in;
  for (;;) {
    const int ra = rank(*a), rb = rank(*b);
    if (ra != rb) return ra < rb ? -1 : 1;
    switch (a->kind()) {
      case TermKind::var:
        return three_way(a->var_index(), b->var_index());
      case TermKind::number:
        return three_way(a->number_value(), b->number_value());
      case TermKind::string: {
        const int c = a->string_value().compare(b->string_value());
        return c < 0 ? -1 : (c > 0 ? 1 : 0);
      }
      default:
        break;
    }
    const std::size_t na = struct_arity(*a), nb = struct_arity(*b);
    if (na != nb) return na < nb ? -1 : 1;
    if (const int c = struct_name(*a).compare(struct_name(*b)); c != 0) return c < 0 ? -1 : 1;
    if (a->negated() != b->negated()) return a->negated() ? 1 : -1;
    if (na == 0) return 0;
    for (std::size_t i = 0; i + 1 < na; ++i)
      if (const int c = compare_terms(struct_arg(*a, i), struct_arg(*b, i)); c != 0) return c;
    // The last argument (a list's tail) loops instead of recursing.
    a = &struct_arg(*a, na - 1);
    b = &struct_arg(*b, na - 1);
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
  auto mix = [](std::size_t h, std::size_t v) { return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)); };
  switch (t.kind()) {
    case TermKind::atom: return mix(1, t.atom_id());
    case TermKind::var: return mix(2, t.var_index());
    case TermKind::number: {
      const double d = t.number_value();
      return mix(3, std::hash<double>{}(d == 0 ? 0.0 : d));
    }
    case TermKind::string: return mix(4, std::hash<std::string_view>{}(t.string_value()));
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
