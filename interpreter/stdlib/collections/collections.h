// The collections family: Jason 3's .set.*, .queue.* and .map.* (jason/stdlib/set, queue,
// map), which change a set, queue or map bound to a variable in place (terms/collection.h).
#pragma once

#include <optional>

#include "agent/internal_action.h"
#include "terms/collection.h"

namespace teamd::stdlib {

void register_set_actions(IaRegistry& registry);
void register_queue_actions(IaRegistry& registry);
void register_map_actions(IaRegistry& registry);

// The collection of kind `kind` in argument 0, or a new one bound to it when it is free
// (Jason's getSet and getMap; a queue must exist); nullopt for anything else.
std::optional<Term> collection_arg(IaCall& call, CollectionKind kind, bool create);

}  // namespace teamd::stdlib
