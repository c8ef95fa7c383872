// Registration of the plans family.
#include "stdlib/families.h"

namespace teamd {

void register_plans(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
