// Registration of the goals family.
#include "stdlib/families.h"

namespace teamd {

void register_goals(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
