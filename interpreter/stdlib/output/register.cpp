// Registration of the output family.
#include "stdlib/families.h"
#include "stdlib/output/output.h"

namespace teamd {

void register_output(IaRegistry& registry) {
  stdlib::register_print(registry);
  stdlib::register_printf(registry);
  stdlib::register_puts(registry);
  stdlib::register_log(registry);
}

}  // namespace teamd
