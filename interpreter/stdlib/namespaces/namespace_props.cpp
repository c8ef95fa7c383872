// .namespace_set_prop(NS, Key, Value) and .namespace_get_prop(NS, Key, Value[, Default])
// (Jason 3.3): properties of a namespace kept with the belief base. With Key free,
// .namespace_get_prop backtracks over the keys (in the order Jason's hash map gives them,
// see java_hash_order) and .namespace_get_prop(NS, Key) enumerates the keys alone.
#include "agent/action_context.h"
#include "stdlib/namespaces/namespaces.h"
#include "stdlib/support/ia_support.h"
#include "terms/namespace.h"

namespace teamd::stdlib {
namespace {

IaResult set_prop(IaCall& call) {
  if (auto error = check_arity(call, "namespace_set_prop", 3, 3)) return std::move(*error);
  const Term ns = arg_value(call, 0);
  const Term key = arg_value(call, 1);
  if (!ns.is_atom() || !key.is_atom())
    return wrong_argument("namespace_set_prop", "the namespace and the key must be atoms.");
  call.agent().beliefs().set_namespace_prop(ns.atom_id(), key.atom_id(), arg_value(call, 2));
  return IaResult::success();
}

IaResult get_prop(IaCall& call) {
  if (auto error = check_arity(call, "namespace_get_prop", 2, 4)) return std::move(*error);
  const Term ns = arg_value(call, 0);
  const Term key = arg_value(call, 1);
  if (!ns.is_atom()) return wrong_argument("namespace_get_prop", "first argument must be an atom.");
  const BeliefBase& beliefs = call.agent().beliefs();
  if (!key.is_var()) {
    if (!key.is_atom())
      return wrong_argument("namespace_get_prop", "second argument must be an atom or variable.");
    if (call.arity() < 3)
      return truth(beliefs.namespace_prop(ns.atom_id(), key.atom_id()) != nullptr);
    if (const Term* value = beliefs.namespace_prop(ns.atom_id(), key.atom_id()))
      return truth(unify_arg(call, 2, *value));
    if (call.arity() == 4) return truth(unify_arg(call, 2, arg_value(call, 3)));
    return IaResult::fail();
  }
  struct Prop {
    AtomId key;
    Term value;
  };
  std::vector<Prop> props;
  for (const AtomId k : java_hash_order(beliefs.namespace_prop_keys(ns.atom_id())))
    props.push_back({k, *beliefs.namespace_prop(ns.atom_id(), k)});
  const ArgRef key_arg = arg_ref(call, 1);
  const bool with_value = call.arity() >= 3;
  const ArgRef value_arg = with_value ? arg_ref(call, 2) : ArgRef{};
  std::size_t next = 0;
  return IaResult::solutions(generator(
      [props = std::move(props), key_arg, value_arg, with_value, next](Bindings& env) mutable {
        while (next < props.size()) {
          const Prop& prop = props[next++];
          const Bindings::Mark mark = env.mark();
          if (unify_ref(env, key_arg, Term::atom(prop.key)) &&
              (!with_value || unify_ref(env, value_arg, prop.value)))
            return true;
          env.undo(mark);
        }
        return false;
      }));
}

}  // namespace

void register_namespace_props(IaRegistry& registry) {
  registry.add(".namespace_set_prop", set_prop);
  registry.add(".namespace_get_prop", get_prop);
}

}  // namespace teamd::stdlib
