// .intend(G), .desire(G), .intention(Id, State, Stack), .current_intention(I): what the
// agent is committed to, as backtracking internal actions.
#include <algorithm>

#include "agent/agent.h"
#include "agent/plan_text.h"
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

// Jason's IntendedMeans.getAsTerm: im(Label, {Trigger}, {RemainingBody}, Unifier), the label
// with the plan's code_src and code_line, the unifier as [map(_, Value), ...] of bound variables.
Term describe_intended_means(const IntendedMeans& im) {
  static const AtomId im_functor = intern("im"), plan_term = intern("$plan"),
                      body_term = intern("$body"), map_functor = intern("map");
  Term label;
  Body remaining;
  Term unifier = Term::list({});
  if (im.plan) {
    const Plan& plan = *im.plan;
    Term annots = plan.label.annots();
    annots = add_annot(annots, Term::structure(intern("code_src"),
                                               {Term::string(plan.pos.file == atoms::nil
                                                                 ? std::string_view("no_code")
                                                                 : atom_name(plan.pos.file))}));
    annots = add_annot(annots, Term::structure(intern("code_line"),
                                               {Term::number(static_cast<double>(plan.pos.line))}));
    label = with_annots(plan.label, annots);
    if (!im.cursors.empty() && im.cursors.front().body) {
      const Body& body = *im.cursors.front().body;
      const std::size_t from = std::min(im.cursors.front().index, body.size());
      remaining.assign(body.begin() + static_cast<std::ptrdiff_t>(from), body.end());
    }
    // Fresh slots for the keys, so that each key is a distinct free variable after resolve.
    std::vector<std::uint32_t> bound;
    for (std::uint32_t slot = 0; slot < plan.var_count && slot < im.env.size(); ++slot)
      if (im.env.is_bound(slot)) bound.push_back(slot);
    Bindings env = im.env;
    const std::uint32_t keys = env.allocate(static_cast<std::uint32_t>(bound.size()));
    std::vector<Term> pairs;
    for (std::size_t k = 0; k < bound.size(); ++k) {
      const AtomId name = bound[k] < plan.var_names.size() ? plan.var_names[bound[k]] : atoms::nil;
      pairs.push_back(Term::structure(map_functor, {Term::var(keys + static_cast<std::uint32_t>(k), name),
                                                    Term::var(bound[k], name)}));
    }
    unifier = resolve(Term::list(pairs), 0, env);
  }
  return Term::structure(im_functor, {label,
                                      Term::structure(plan_term, {Term::string(to_string(im.trigger))}),
                                      Term::structure(body_term, {Term::string(body_to_string(remaining))}),
                                      unifier});
}

Term describe_intention(const Intention& intention) {
  std::vector<Term> stack;
  for (auto it = intention.stack.rbegin(); it != intention.stack.rend(); ++it)
    stack.push_back(describe_intended_means(**it));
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
