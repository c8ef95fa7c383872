// Registration of the strings family.
#include "stdlib/families.h"
#include "stdlib/strings/strings.h"

namespace teamd {

void register_strings(IaRegistry& registry) {
  stdlib::register_string(registry);
  stdlib::register_term2string(registry);
  stdlib::register_substring(registry);
  stdlib::register_case(registry);
  stdlib::register_replace(registry);
}

}  // namespace teamd
