// The lists family (most also accept strings, as in Jason): one registration function per
// action, each in its own file. Backtracking actions (.member, .nth with a free index,
// .sublist, .prefix, .suffix, .range) return IaResult::solutions.
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

void register_member(IaRegistry& registry);
void register_nth(IaRegistry& registry);
void register_concat(IaRegistry& registry);
void register_delete(IaRegistry& registry);
void register_reverse(IaRegistry& registry);
void register_sort(IaRegistry& registry);
void register_min_max(IaRegistry& registry);         // .min .max
void register_set_operations(IaRegistry& registry);  // .union .intersection .difference
void register_sublist(IaRegistry& registry);
void register_prefix(IaRegistry& registry);
void register_suffix(IaRegistry& registry);
void register_range(IaRegistry& registry);
void register_shuffle(IaRegistry& registry);
void register_empty(IaRegistry& registry);
void register_length(IaRegistry& registry);

}  // namespace teamd::stdlib
