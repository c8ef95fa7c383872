// Registration of the namespace family.
#include "stdlib/families.h"
#include "stdlib/namespaces/namespaces.h"

namespace teamd {

void register_namespaces(IaRegistry& registry) {
  stdlib::register_namespace(registry);
  stdlib::register_namespace_props(registry);
  stdlib::register_include(registry);
}

}  // namespace teamd
