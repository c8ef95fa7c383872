// Plan body terms: chains of "$body"(Formula, Rest).
#include "terms/plan_term.h"

namespace teamd {

Term body_term(std::span<const Term> formulas, Term rest, PlanForm form) {
  Term out = std::move(rest);
  for (std::size_t i = formulas.size(); i-- > 0;)
    out = Term::structure(body_term_functor(form), std::vector<Term>{formulas[i], std::move(out)});
  return out;
}

std::vector<Term> body_formulas(const Term& body, Term* rest) {
  std::vector<Term> out;
  const Term* cursor = &body;
  while (cursor->is_structure() && is_body_term(*cursor)) {
    out.push_back(cursor->arg(0));
    cursor = &cursor->arg(1);
  }
  if (rest) *rest = *cursor;
  return out;
}

}  // namespace teamd
