// .union(L1, L2, R), .intersection(L1, L2, R), .difference(L1, L2, R) (Jason's union.java,
// intersection.java, difference.java over ListTermImpl's TreeSet operations): results are
// sorted in Jason's standard order without duplicates. For equal elements the union keeps
// the one from L2 (Jason adds L2 to the set first).
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/support/jason_order.h"
#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

bool contains(const std::vector<Term>& items, const Term& t) {
  for (const Term& x : items)
    if (jason_compare(x, t) == 0) return true;
  return false;
}

template <typename Op>
IaResult set_operation(IaCall& call, std::string_view name, Op op) {
  if (auto error = check_arity(call, name, 3, 3)) return std::move(*error);
  const Term l1 = arg_value(call, 0);
  const Term l2 = arg_value(call, 1);
  const Term target = arg_value(call, 2);
  if (!l1.is_list())
    return wrong_argument(name, "first argument '" + to_string(l1) + "'is not a list.");
  if (!l2.is_list())
    return wrong_argument(name, "second argument '" + to_string(l2) + "'is not a list.");
  if (!target.is_var() && !target.is_list())
    return wrong_argument(name,
                          "last argument '" + to_string(target) + "'is not a list nor a variable.");
  return truth(unify_arg(call, 2, Term::list(op(list_items(l1), list_items(l2)))));
}

}  // namespace

void register_set_operations(IaRegistry& registry) {
  registry.add(".union", [](IaCall& call) {
    return set_operation(call, "union", [](std::vector<Term> a, std::vector<Term> b) {
      b.insert(b.end(), a.begin(), a.end());
      return jason_set(b);
    });
  });
  registry.add(".intersection", [](IaCall& call) {
    return set_operation(call, "intersection", [](std::vector<Term> a, std::vector<Term> b) {
      std::vector<Term> out;
      for (Term& t : jason_set(b))
        if (contains(a, t)) out.push_back(std::move(t));
      return out;
    });
  });
  registry.add(".difference", [](IaCall& call) {
    return set_operation(call, "difference", [](std::vector<Term> a, std::vector<Term> b) {
      std::vector<Term> out;
      for (Term& t : jason_set(a))
        if (!contains(b, t)) out.push_back(std::move(t));
      return out;
    });
  });
}

}  // namespace teamd::stdlib
