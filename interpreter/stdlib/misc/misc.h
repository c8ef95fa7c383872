// The misc family: .random .set_random_seed .time .date .nano_time .my_name .all_names
// .version .fail .list_files.
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

// The Jason version .version reports (teamd follows Jason 3.3's semantics).
inline constexpr const char* kJasonVersion = "3.3.2";

void register_random(IaRegistry& registry);  // .random .set_random_seed
void register_clock(IaRegistry& registry);   // .time .date .nano_time
void register_names(IaRegistry& registry);   // .my_name .all_names
void register_version(IaRegistry& registry);
void register_fail(IaRegistry& registry);
void register_list_files(IaRegistry& registry);  // list_files.cpp

}  // namespace teamd::stdlib
