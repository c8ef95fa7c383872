// Registration of the beliefs family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_beliefs(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
