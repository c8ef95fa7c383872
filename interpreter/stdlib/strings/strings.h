// The strings family: .string .term2string .substring .lower_case .upper_case .replace.
// Where Jason expects a string but gets another term it uses the term's printed text;
// indices and lengths count UTF-16 units, as Java's do.
#pragma once

#include "agent/internal_action.h"

namespace teamd::stdlib {

void register_string(IaRegistry& registry);
void register_term2string(IaRegistry& registry);
void register_substring(IaRegistry& registry);
void register_case(IaRegistry& registry);  // .lower_case .upper_case
void register_replace(IaRegistry& registry);

}  // namespace teamd::stdlib
