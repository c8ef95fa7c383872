// .abolish(Pattern) (Jason's abolish.java, Agent.abolish): removes every belief (not rule)
// that Pattern unifies with (Pattern's annotations a subset of the belief's), with all
// its annotations, each with an external -b event. A free Pattern (or _[source(a)]) matches
// every belief.
#include "agent/action_context.h"
#include "logic/unify.h"
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"
#include "terms/annotated_var.h"

namespace teamd::stdlib {

void register_abolish(IaRegistry& registry) {
  registry.add(".abolish", [](IaCall& call) {
    if (auto error = check_arity(call, "abolish", 1, 1)) return std::move(*error);
    const auto pattern = call.deref(0);
    const Term literal = *pattern.term;
    const std::uint32_t offset = pattern.offset;
    if ((!literal.is_literal() || literal.is_nil()) && !literal.is_var())
      return wrong_argument("abolish", "first argument must be a literal or variable.");
    ActionContext& agent = call.agent();
    const std::vector<BeliefPtr> candidates = literal.is_var() || is_annotated_var(literal)
                                                  ? agent.beliefs().all()
                                                  : *agent.beliefs().candidates(literal);
    Bindings& env = call.env();
    std::vector<Term> doomed;
    for (const BeliefPtr& belief : candidates) {
      if (belief->is_rule()) continue;
      const Bindings::Mark mark = env.mark();
      const std::uint32_t base = env.allocate(belief->var_count);
      if (unify(literal, offset, belief->literal, base, env)) doomed.push_back(belief->literal);
      env.undo(mark);
    }
    for (const Term& belief : doomed) agent.remove_belief(belief, nullptr);
    return IaResult::success();
  });
}

}  // namespace teamd::stdlib
