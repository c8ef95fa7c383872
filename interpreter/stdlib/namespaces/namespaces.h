// The namespace family of internal actions (Jason's modules): .namespace, .namespace_get_prop,
// .namespace_set_prop and .include, one file each.
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

void register_namespace(IaRegistry& registry);        // .namespace(NS)
void register_namespace_props(IaRegistry& registry);  // .namespace_set_prop, .namespace_get_prop
void register_include(IaRegistry& registry);          // .include(File[, NS])

}  // namespace teamd::stdlib
