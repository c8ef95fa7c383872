// Registration of the types family.
#include "stdlib/families.h"
#include "stdlib/types/types.h"

namespace teamd {

void register_types(IaRegistry& registry) {
  stdlib::register_type_tests(registry);
  stdlib::register_type(registry);
  stdlib::register_copy_term(registry);
  stdlib::register_internal_action(registry);
}

}  // namespace teamd
