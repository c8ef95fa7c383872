// Registration of the strings family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_strings(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
