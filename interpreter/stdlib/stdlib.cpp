// The standard library's registration: every family in turn.
#include "stdlib/stdlib.h"

#include "stdlib/families.h"

namespace teamd {

void register_standard_library(IaRegistry& registry) {
  register_output(registry);
  register_lists(registry);
  register_strings(registry);
  register_types(registry);
  register_queries(registry);
  register_beliefs(registry);
  register_misc(registry);
  register_communication(registry);
  register_timing(registry);
  register_goals(registry);
  register_plans(registry);
  register_mas(registry);
  register_namespaces(registry);
  register_collections(registry);
}

}  // namespace teamd
