// Registration of the timing family.
#include "stdlib/families.h"
#include "stdlib/timing/timing.h"

namespace teamd {

void register_timing(IaRegistry& registry) {
  register_wait(registry);
  register_at(registry);
}

}  // namespace teamd
