// Registration of the queries family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_queries(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
