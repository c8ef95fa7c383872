// Registration of the timing family.
#include "stdlib/families.h"

namespace teamd {

void register_timing(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
