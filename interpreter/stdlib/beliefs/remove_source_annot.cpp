// .remove_source_annot(L, R) (Jason's remove_source_annot.java): R = L without its
// source(_) annotations; for a list, each element (not recursively).
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_remove_source_annot(IaRegistry& registry) {
  registry.add(".remove_source_annot", [](IaCall& call) {
    if (call.arity() < 2) return java_exception();
    const Term in = arg_value(call, 0);
    if (in.is_list()) {
      std::vector<Term> items = list_items(in);
      for (Term& item : items) item = remove_sources(item);
      return truth(unify_value(call, Term::list(items), 1));
    }
    return truth(unify_value(call, remove_sources(in), 1));
  });
}

}  // namespace teamd::stdlib
