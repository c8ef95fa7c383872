// Registration of the mas family.
#include "stdlib/families.h"

namespace teamd {

void register_mas(IaRegistry& registry) { (void)registry; }

}  // namespace teamd
