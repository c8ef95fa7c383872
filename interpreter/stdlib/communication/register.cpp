// Registration of the communication family.
#include "stdlib/communication/send_family.h"
#include "stdlib/families.h"

namespace teamd {

void register_communication(IaRegistry& registry) { register_send(registry); }

}  // namespace teamd
