// .set.create .set.add .set.add_all .set.remove .set.union .set.difference .set.intersection
// .set.clear .set.copy .set.to_list (Jason's jason/stdlib/set): a set of terms in Jason's
// order, without duplicates. All but create make the set when argument 0 is free; an
// argument that is neither a set nor free is a Java exception in Jason (NullPointerException),
// an error here too.
#include "stdlib/collections/collections.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

namespace {

using SetStep = IaResult (*)(IaCall& call, Collection& set);

void add_set_action(IaRegistry& registry, std::string_view name, std::size_t arity, SetStep step) {
  std::string full = ".set.";
  full += name;
  registry.add(full, [name, arity, step](IaCall& call) {
    if (auto error = check_arity(call, name, arity, arity)) return std::move(*error);
    auto set = collection_arg(call, CollectionKind::set, true);
    if (!set) return java_exception();
    return step(call, collection_of(*set));
  });
}

// The list in argument 1 (Jason casts it to a Java collection: a list, else an exception).
std::optional<std::vector<Term>> list_arg(IaCall& call) {
  const Term list = arg_value(call, 1);
  if (!list.is_list()) return std::nullopt;
  return list_items(list);
}

}  // namespace

void register_set_actions(IaRegistry& registry) {
  registry.add(".set.create", [](IaCall& call) {
    if (auto error = check_arity(call, "create", 1, 1)) return std::move(*error);
    if (!arg_value(call, 0).is_var()) return IaResult::fail();
    return truth(unify_arg(call, 0, make_collection(CollectionKind::set)));
  });
  add_set_action(registry, "add", 2, [](IaCall& call, Collection& set) {
    set.add(arg_value(call, 1));
    return IaResult::success();
  });
  add_set_action(registry, "remove", 2, [](IaCall& call, Collection& set) {
    set.remove(arg_value(call, 1));
    return IaResult::success();
  });
  add_set_action(registry, "clear", 1, [](IaCall&, Collection& set) {
    set.clear();
    return IaResult::success();
  });
  const SetStep add_all = [](IaCall& call, Collection& set) {
    auto items = list_arg(call);
    if (!items) return java_exception();
    for (const Term& t : *items) set.add(t);
    return IaResult::success();
  };
  add_set_action(registry, "add_all", 2, add_all);
  add_set_action(registry, "union", 2, add_all);
  add_set_action(registry, "difference", 2, [](IaCall& call, Collection& set) {
    auto items = list_arg(call);
    if (!items) return java_exception();
    set.remove_all(*items);
    return IaResult::success();
  });
  add_set_action(registry, "intersection", 2, [](IaCall& call, Collection& set) {
    auto items = list_arg(call);
    if (!items) return java_exception();
    set.retain_only(*items);
    return IaResult::success();
  });
  add_set_action(registry, "copy", 2, [](IaCall& call, Collection& set) {
    return truth(unify_value(call, set.copy(), 1));
  });
  add_set_action(registry, "to_list", 2, [](IaCall& call, Collection& set) {
    return truth(unify_arg(call, 1, Term::list(set.items())));
  });
}

}  // namespace teamd::stdlib
