// Registration of the queries family.
#include "stdlib/families.h"
#include "stdlib/queries/queries.h"

namespace teamd {

void register_queries(IaRegistry& registry) {
  stdlib::register_findall(registry);
  stdlib::register_setof(registry);
  stdlib::register_count(registry);
  stdlib::register_eval(registry);
}

}  // namespace teamd
