// .intend(G), .desire(G), .intention(Id, State, Stack), .current_intention(I): what the
// agent is committed to, as backtracking internal actions.
#include "agent/agent.h"
#include "logic/unify.h"
#include "stdlib/goals/goals.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

// Yields each candidate in turn unified with argument `arg`.
class Candidates final : public SolutionSource {
 public:
  Candidates(IaCall& call, std::size_t arg, std::vector<Term> items)
      : pattern_(call.raw_arg(arg)), offset_(call.offset()), items_(std::move(items)) {}
  bool next(Bindings& env) override {
    while (index_ < items_.size()) {
      const Term& item = items_[index_++];
      const std::uint32_t span = var_span(item);
      const std::uint32_t offset = span ? env.allocate(span) : 0;
      if (unify(pattern_, offset_, item, offset, env)) return true;
    }
    return false;
  }

 private:
  Term pattern_;
  std::uint32_t offset_;
  std::vector<Term> items_;
  std::size_t index_ = 0;
};

std::vector<Term> intended_goals(Agent& agent, bool include_suspended) {
  std::vector<Term> goals;
  for (const auto& [id, intention] : agent.intentions()) {
    if (!include_suspended && intention->suspended_by_user) continue;
    for (auto it = intention->stack.rbegin(); it != intention->stack.rend(); ++it) {
      const Trigger& t = (*it)->trigger;
      if (t.op == TriggerOp::add && t.type == TriggerType::achieve) goals.push_back(t.literal);
    }
  }
  return goals;
}

IaResult intend(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".intend needs a goal", "wrong_arguments");
  return IaResult::solutions(std::make_unique<Candidates>(call, 0, intended_goals(call.agent(), false)));
}

IaResult desire(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".desire needs a goal", "wrong_arguments");
  std::vector<Term> goals;
  for (const Event& e : call.agent().events())
    if (e.trigger.op == TriggerOp::add && e.trigger.type == TriggerType::achieve)
      goals.push_back(e.trigger.literal);
  for (Term& g : intended_goals(call.agent(), true)) goals.push_back(std::move(g));
  return IaResult::solutions(std::make_unique<Candidates>(call, 0, std::move(goals)));
}

Term describe_intention(const Intention& intention) {
  std::vector<Term> stack;
  for (auto it = intention.stack.rbegin(); it != intention.stack.rend(); ++it) {
    const IntendedMeans& im = **it;
    stack.push_back(Term::structure(intern("im"), {im.plan ? im.plan->label : Term(),
                                                   Term::string(to_string(im.trigger))}));
  }
  return Term::structure(intern("intention"),
                         {Term::number(static_cast<double>(intention.id)), Term::list(stack)});
}

IaResult current_intention(IaCall& call) {
  Intention* current = call.agent().current_intention();
  if (!current || call.arity() < 1) return IaResult::fail();
  return call.unify_arg(0, describe_intention(*current)) ? IaResult::success() : IaResult::fail();
}

IaResult intention(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".intention needs arguments", "wrong_arguments");
  std::vector<Term> ids;
  for (const auto& [id, i] : call.agent().intentions()) ids.push_back(Term::number(static_cast<double>(id)));
  return IaResult::solutions(std::make_unique<Candidates>(call, 0, std::move(ids)));
}

}  // namespace

void register_intend(IaRegistry& registry) {
  registry.add(".intend", intend);
  registry.add(".desire", desire);
  registry.add(".current_intention", current_intention);
  registry.add(".intention", intention);
}

}  // namespace teamd
