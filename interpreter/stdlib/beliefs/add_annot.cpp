// .add_annot(L, A, R) (Jason's add_annot.java): R = L with the annotation A added (in
// Jason's annotation order); a list has A added to each of its literal elements, lists
// inside it too; other terms are left as they are. A list A is one annotation.
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/support/jason_order.h"

namespace teamd::stdlib {
namespace {

Term add_to(const Term& t, const Term& annot) {
  if (t.is_list()) {
    std::vector<Term> items = list_items(t);
    for (Term& item : items) item = add_to(item, annot);
    return Term::list(items);
  }
  if (t.is_literal()) return with_annots(t, jason_add_annot(t.annots(), annot));
  return t;
}

}  // namespace

void register_add_annot(IaRegistry& registry) {
  registry.add(".add_annot", [](IaCall& call) {
    if (auto error = check_arity(call, "add_annot", 3, 3)) return std::move(*error);
    return truth(unify_value(call, add_to(arg_value(call, 0), arg_value(call, 1)), 2));
  });
}

}  // namespace teamd::stdlib
