// Jason's compareTo, class by class (NumberTermImpl, StringTermImpl, ListTermImpl, Atom,
// VarTerm, UnnamedVar), flattened into one function over teamd's term kinds.
#include "stdlib/support/jason_order.h"

#include <algorithm>
#include <string>

#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

enum Rank { number = 0, string = 1, list = 2, literal = 3, named_var = 4, unnamed_var = 5 };

bool is_unnamed(const Term& v) {
  return v.var_name() == atoms::anonymous || v.var_name() == atoms::nil;
}

Rank rank(const Term& t) {
  switch (t.kind()) {
    case TermKind::number: return number;
    case TermKind::string: return string;
    case TermKind::cons: return list;
    case TermKind::var: return is_unnamed(t) ? unnamed_var : named_var;
    case TermKind::atom: return t.is_nil() ? list : literal;
    default: return literal;  // structures and unevaluated expressions
  }
}

int sign(int c) { return c < 0 ? -1 : (c > 0 ? 1 : 0); }
int three_way(double a, double b) { return a < b ? -1 : (a > b ? 1 : 0); }

// Functor text, arguments of a literal or an expression printed as a structure.
std::string_view functor_text(const Term& t) {
  if (t.is_expr()) return t.op() == Op::call ? atom_name(t.function()) : op_text(t.op());
  return atom_name(t.functor());
}
std::span<const Term> arguments(const Term& t) {
  return t.is_expr() ? t.operands() : t.args();
}

int compare_literals(const Term& a, const Term& b) {
  if (const int c = functor_text(a).compare(functor_text(b)); c != 0) return sign(c);
  if (a.negated() != b.negated()) return a.negated() ? 1 : -1;
  const auto xs = arguments(a);
  const auto ys = arguments(b);
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
    if (const int c = jason_compare(xs[i], ys[i]); c != 0) return c;
  if (xs.size() != ys.size()) return xs.size() < ys.size() ? -1 : 1;
  const bool a_has = a.has_annots(), b_has = b.has_annots();
  if (!a_has || !b_has) return a_has == b_has ? 0 : (a_has ? 1 : -1);
  const Term* x = &a.annots();
  const Term* y = &b.annots();
  for (; x->is_cons() && y->is_cons(); x = &x->tail(), y = &y->tail())
    if (const int c = jason_compare(x->head(), y->head()); c != 0) return c;
  if (x->is_cons() != y->is_cons()) return x->is_cons() ? 1 : -1;
  return 0;
}

}  // namespace

int jason_compare(const Term& a_in, const Term& b_in) {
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
      case list:
        // '.'/2 cells and '[]'/0: arguments pairwise, then arity.
        if (a->is_nil() || b->is_nil()) return a->is_nil() == b->is_nil() ? 0 : (a->is_nil() ? -1 : 1);
        if (const int c = jason_compare(a->head(), b->head()); c != 0) return c;
        a = &a->tail();
        b = &b->tail();
        continue;
    }
  }
}

void jason_sort(std::vector<Term>& items) {
  std::stable_sort(items.begin(), items.end(),
                   [](const Term& x, const Term& y) { return jason_compare(x, y) < 0; });
}

std::vector<Term> jason_set(const std::vector<Term>& items) {
  std::vector<Term> sorted = items;
  jason_sort(sorted);
  std::vector<Term> out;
  for (const Term& t : sorted)
    if (out.empty() || jason_compare(out.back(), t) != 0) out.push_back(t);
  return out;
}

Term jason_add_annot(const Term& annots, const Term& annot) {
  Term tail;
  std::vector<Term> items = list_items(annots, &tail);
  auto it = items.begin();
  for (; it != items.end(); ++it) {
    const int c = jason_compare(annot, *it);
    if (c == 0) return annots;
    if (c < 0) break;
  }
  items.insert(it, annot);
  return Term::list(items, tail);
}

}  // namespace teamd::stdlib
