// Registration of the lists family.
#include "stdlib/families.h"
#include "stdlib/lists/lists.h"

namespace teamd {

void register_lists(IaRegistry& registry) {
  stdlib::register_member(registry);
  stdlib::register_nth(registry);
  stdlib::register_concat(registry);
  stdlib::register_delete(registry);
  stdlib::register_reverse(registry);
  stdlib::register_sort(registry);
  stdlib::register_min_max(registry);
  stdlib::register_set_operations(registry);
  stdlib::register_sublist(registry);
  stdlib::register_prefix(registry);
  stdlib::register_suffix(registry);
  stdlib::register_range(registry);
  stdlib::register_shuffle(registry);
  stdlib::register_empty(registry);
  stdlib::register_length(registry);
}

}  // namespace teamd
