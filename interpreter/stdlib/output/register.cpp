// Registration of the output family (to be filled action by action).
#include "stdlib/families.h"

namespace teamd {

void register_output(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
