// .perceive (Jason's perceive.java): Jason asks the architecture for percepts at once and
// revises the belief base with them. teamd's environment pushes percepts to the agent as
// they change (the runtime applies them at the start of each cycle), so there is nothing
// to pull: the action just succeeds.
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_perceive(IaRegistry& registry) {
  registry.add(".perceive", [](IaCall& call) {
    if (auto error = check_arity(call, "perceive", 0, 0)) return std::move(*error);
    return IaResult::success();
  });
}

}  // namespace teamd::stdlib
