// Jason's compareTo, class by class (NumberTermImpl, StringTermImpl, ListTermImpl, Atom,
// VarTerm, UnnamedVar), flattened into one function over teamd's term kinds.
#include "stdlib/support/jason_order.h"

#include <algorithm>
#include <string>

#include "terms/term_order.h"

namespace teamd::stdlib {

int jason_compare(const Term& a, const Term& b) { return compare_terms(a, b); }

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
