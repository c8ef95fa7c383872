// .map.create .map.put .map.get .map.remove .map.key .map.value .map.clear .map.copy (Jason's
// jason/stdlib/map): a map from terms to terms, its keys in Jason's order. All but create
// make the map when argument 0 is free. .map.get(M, K, V[, Default]) fails for a missing key
// (or gives Default); .map.remove(M, K, V) fails for a missing key; .map.key and .map.value
// backtrack over the keys and values.
#include "stdlib/collections/collections.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

namespace {

using MapStep = IaResult (*)(IaCall& call, Collection& map);

void add_map_action(IaRegistry& registry, std::string_view name, std::size_t min, std::size_t max,
                    MapStep step) {
  std::string full = ".map.";
  full += name;
  registry.add(full, [name, min, max, step](IaCall& call) {
    if (auto error = check_arity(call, name, min, max)) return std::move(*error);
    auto map = collection_arg(call, CollectionKind::map, true);
    if (!map) return java_exception();
    return step(call, collection_of(*map));
  });
}

// Backtracks over `items`, unifying argument 1 with each.
IaResult each_of(IaCall& call, std::vector<Term> items) {
  const ArgRef pattern = arg_ref(call, 1);
  std::size_t next = 0;
  return IaResult::solutions(
      generator([items = std::move(items), pattern, next](Bindings& env) mutable {
        while (next < items.size())
          if (unify_ref(env, pattern, items[next++])) return true;
        return false;
      }));
}

}  // namespace

void register_map_actions(IaRegistry& registry) {
  registry.add(".map.create", [](IaCall& call) {
    if (auto error = check_arity(call, "create", 1, 1)) return std::move(*error);
    if (!arg_value(call, 0).is_var()) return IaResult::fail();
    return truth(unify_arg(call, 0, make_collection(CollectionKind::map)));
  });
  add_map_action(registry, "put", 3, 3, [](IaCall& call, Collection& map) {
    map.put(arg_value(call, 1), arg_value(call, 2));
    return IaResult::success();
  });
  add_map_action(registry, "get", 3, 4, [](IaCall& call, Collection& map) {
    if (auto value = map.get(arg_value(call, 1))) return truth(unify_arg(call, 2, *value));
    if (call.arity() == 4) return truth(unify_arg(call, 2, arg_value(call, 3)));
    return IaResult::fail();
  });
  add_map_action(registry, "remove", 3, 3, [](IaCall& call, Collection& map) {
    auto value = map.take(arg_value(call, 1));
    return truth(value && unify_arg(call, 2, *value));
  });
  add_map_action(registry, "key", 2, 2,
                 [](IaCall& call, Collection& map) { return each_of(call, map.items()); });
  add_map_action(registry, "value", 2, 2,
                 [](IaCall& call, Collection& map) { return each_of(call, map.values()); });
  add_map_action(registry, "clear", 1, 1, [](IaCall&, Collection& map) {
    map.clear();
    return IaResult::success();
  });
  add_map_action(registry, "copy", 2, 2, [](IaCall& call, Collection& map) {
    return truth(unify_value(call, map.copy(), 1));
  });
}

}  // namespace teamd::stdlib
