// Registration of the types family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_types(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
