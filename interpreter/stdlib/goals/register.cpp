// Registration of the goals family.
#include "stdlib/families.h"
#include "stdlib/goals/goals.h"

namespace teamd {

void register_goals(IaRegistry& registry) {
  register_intend(registry);
  register_drop_goal(registry);
  register_suspend(registry);
  register_signal(registry);
  register_done(registry);
}

}  // namespace teamd
