// Registration of the misc family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_misc(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
