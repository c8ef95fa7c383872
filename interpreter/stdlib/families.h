// One registration function per family of internal actions, each in its own folder of
// stdlib/ with one file per action. Called by register_standard_library().
#pragma once

#include "agent/internal_action.h"

namespace teamd {

void register_output(IaRegistry& registry);         // .print .println .printf .puts .log
void register_lists(IaRegistry& registry);          // .member .nth .sort .union ... .range
void register_strings(IaRegistry& registry);        // .substring .upper_case .term2string ...
void register_types(IaRegistry& registry);          // .ground .atom .number .list .type ...
void register_queries(IaRegistry& registry);        // .findall .setof .count .eval ...
void register_beliefs(IaRegistry& registry);        // .abolish .asserta .add_annot .belief ...
void register_misc(IaRegistry& registry);           // .random .time .date .my_name .fail ...
void register_communication(IaRegistry& registry);  // .send .broadcast
void register_timing(IaRegistry& registry);         // .wait
void register_goals(IaRegistry& registry);          // .intend .desire .drop_* .succeed_goal ...
void register_plans(IaRegistry& registry);          // .add_plan .remove_plan .relevant_plans ...
void register_mas(IaRegistry& registry);            // .stopMAS .create_agent .kill_agent .df_*
void register_namespaces(IaRegistry& registry);     // .namespace .namespace_*_prop .include
void register_collections(IaRegistry& registry);    // .set.* .queue.* .map.*

}  // namespace teamd
