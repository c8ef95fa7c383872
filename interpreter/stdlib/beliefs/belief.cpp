// .belief(Pattern) (Jason's belief.java): backtracks over the facts of the belief base
// that Pattern unifies with (annotations of Pattern a subset of the fact's), in belief
// base order; rules are skipped, except rules whose body is `true`. Unlike a plain query
// it never runs rules and never enumerates annotation subsets.
#include "agent/action_context.h"
#include "logic/unify.h"
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_belief(IaRegistry& registry) {
  registry.add(".belief", [](IaCall& call) {
    if (call.arity() == 0) return java_exception();
    const auto pattern = call.deref(0);
    const Term literal = *pattern.term;
    const std::uint32_t offset = pattern.offset;
    if (literal.is_var()) {
      // Jason's candidate beliefs of an unbound variable: all of them.
    } else if (!literal.is_literal() || literal.is_nil()) {
      return java_exception();  // a cast to Literal in Jason
    }
    ActionContext& agent = call.agent();
    auto candidates = std::make_shared<const std::vector<BeliefPtr>>(
        literal.is_var() ? agent.beliefs().all() : *agent.beliefs().candidates(literal));
    std::size_t next = 0;
    return IaResult::solutions(
        generator([candidates, literal, offset, next](Bindings& env) mutable {
          while (next < candidates->size()) {
            const Belief& belief = *(*candidates)[next++];
            if (belief.is_rule()) continue;
            const std::uint32_t base = env.allocate(belief.var_count);
            if (unify(literal, offset, belief.literal, base, env)) return true;
          }
          return false;
        }));
  });
}

}  // namespace teamd::stdlib
