// Registration of the lists family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_lists(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
