// Registration of the plans family.
#include "stdlib/families.h"
#include "stdlib/plans/plans.h"

namespace teamd {

void register_plans(IaRegistry& registry) { register_plan_library(registry); }

}  // namespace teamd
