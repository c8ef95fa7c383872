// Registration of the collections family, and the argument helper its actions share.
#include "stdlib/collections/collections.h"
#include "stdlib/families.h"
#include "stdlib/support/ia_support.h"

namespace teamd {

namespace stdlib {

std::optional<Term> collection_arg(IaCall& call, CollectionKind kind, bool create) {
  const Term t = arg_value(call, 0);
  const auto same_kind = [kind](CollectionKind k) {
    const bool queue = k == CollectionKind::queue || k == CollectionKind::priority_queue;
    return k == kind ||
           (queue && (kind == CollectionKind::queue || kind == CollectionKind::priority_queue));
  };
  if (t.is_object() && same_kind(collection_of(t).kind())) return t;
  if (t.is_var() && create) {
    Term made = make_collection(kind);
    if (!unify_arg(call, 0, made)) return std::nullopt;
    return made;
  }
  return std::nullopt;
}

}  // namespace stdlib

void register_collections(IaRegistry& registry) {
  stdlib::register_set_actions(registry);
  stdlib::register_queue_actions(registry);
  stdlib::register_map_actions(registry);
}

}  // namespace teamd
