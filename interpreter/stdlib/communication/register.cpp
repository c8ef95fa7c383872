// Registration of the communication family.
#include "stdlib/families.h"

namespace teamd {

void register_communication(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
