// Registration of the misc family.
#include "stdlib/families.h"
#include "stdlib/misc/misc.h"

namespace teamd {

void register_misc(IaRegistry& registry) {
  stdlib::register_random(registry);
  stdlib::register_clock(registry);
  stdlib::register_names(registry);
  stdlib::register_version(registry);
  stdlib::register_fail(registry);
  stdlib::register_list_files(registry);
}

}  // namespace teamd
