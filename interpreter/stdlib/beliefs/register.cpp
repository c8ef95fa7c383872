// Registration of the beliefs family.
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/families.h"

namespace teamd {

void register_beliefs(IaRegistry& registry) {
  stdlib::register_abolish(registry);
  stdlib::register_assert(registry);
  stdlib::register_belief(registry);
  stdlib::register_add_annot(registry);
  stdlib::register_remove_source_annot(registry);
  stdlib::register_add_nested_source(registry);
  stdlib::register_perceive(registry);
  stdlib::register_rules(registry);
}

}  // namespace teamd
