// Jason's annotation rewrites on literals: delSources (every source(_) annotation removed)
// and the nested source of add_nested_source. Shared by the family's actions.
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/jason_order.h"

namespace teamd::stdlib {

Term remove_sources(const Term& literal) {
  if (!literal.is_literal() || !literal.has_annots()) return literal;
  Term tail;
  std::vector<Term> kept;
  for (const Term& a : list_items(literal.annots(), &tail))
    if (!(a.is_structure() && a.functor() == atoms::source && a.arity() == 1)) kept.push_back(a);
  return with_annots(literal, Term::list(kept, tail));
}

Term add_nested_source(const Term& term, const Term& source) {
  if (term.is_list()) {
    std::vector<Term> items = list_items(term);
    for (Term& item : items) item = add_nested_source(item, source);
    return Term::list(items);
  }
  if (!term.is_literal()) return term;
  // source(S)[every source annotation of the literal]
  Term nested;
  for (const Term& a : list_items(term.annots()))
    if (a.is_literal() && a.functor() == atoms::source) nested = jason_add_annot(nested, a);
  const Term new_source = Term::structure(atoms::source, {source}, nested);
  const Term stripped = remove_sources(term);
  return with_annots(stripped, jason_add_annot(stripped.annots(), new_source));
}

}  // namespace teamd::stdlib
