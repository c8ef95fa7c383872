// .asserta(B) / .assertz(B) (Jason's asserta.java, assertz.java): adds the belief at the
// beginning / end of the belief base with an external +b event when something changed.
// .asserta adds source(self) when B has no source; .assertz adds B as given (Jason's brf
// is called directly). Rules as arguments are not supported by teamd (no rule terms);
// Jason would also store a non-ground fact, which teamd's belief base does not hold.
#include "agent/action_context.h"
#include "logic/belief_base.h"
#include "stdlib/beliefs/beliefs.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/support/jason_order.h"

namespace teamd::stdlib {
namespace {

IaResult assert_belief(IaCall& call, std::string_view name, BeliefBase::Where where,
                       bool add_self) {
  if (auto error = check_arity(call, name, 1, 1)) return std::move(*error);
  Term belief = resolve(call.raw_arg(0), call.offset(), call.env());
  const bool literal = belief.is_literal() && !belief.is_nil();
  if (!literal && !belief.is_ground())
    return wrong_argument(name, "first argument must be a ground literal (or rule).");
  if (!literal) return java_exception();  // a cast to Literal in Jason
  if (!belief.is_ground())
    return wrong_argument(name, "first argument must be a ground literal (or rule).");
  if (add_self && !has_source(belief))
    belief = with_annots(
        belief, jason_add_annot(belief.annots(),
                                Term::structure(atoms::source, {Term::atom(atoms::self)})));
  call.agent().add_belief(belief, where, nullptr);
  return IaResult::success();
}

}  // namespace

void register_assert(IaRegistry& registry) {
  registry.add(".asserta", [](IaCall& call) {
    return assert_belief(call, "asserta", BeliefBase::Where::front, true);
  });
  registry.add(".assertz", [](IaCall& call) {
    return assert_belief(call, "assertz", BeliefBase::Where::back, false);
  });
}

}  // namespace teamd::stdlib
