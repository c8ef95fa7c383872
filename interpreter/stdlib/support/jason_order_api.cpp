// compare_in_jason_order, the public name (<teamd/term.h>) of Jason's standard order.
#include <teamd/term.h>

#include "stdlib/support/jason_order.h"

namespace teamd {

int compare_in_jason_order(const Term& a, const Term& b) { return stdlib::jason_compare(a, b); }

}  // namespace teamd
