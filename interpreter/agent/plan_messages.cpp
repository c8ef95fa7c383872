// tellHow / untellHow / askHow: plans sent as plan terms (or strings) between agents, as
// Jason's kqmlPlans.asl handles them: the receiver of tellHow drops the source annotations
// of the plans' labels and adds source(Sender); askHow is answered with the relevant plans
// as plan terms, their labels without sources (the reply adds the answerer's).
#include "agent/communication.h"
#include "agent/plan_text.h"
#include "agent/relevant_plans.h"
#include "program/plan_as_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term without_sources(const Term& label) {
  if (!label.has_annots()) return label;
  std::vector<Term> kept;
  for (const Term& a : list_items(label.annots()))
    if (!(a.is_structure() && a.functor() == atoms::source && a.arity() == 1)) kept.push_back(a);
  return with_annots(label, Term::list(kept));
}

}  // namespace

void handle_plan_performative(Agent& agent, const Message& m) {
  const std::string_view performative = atom_name(m.performative);
  const Term source = Term::structure(atoms::source, {Term::atom(m.sender)});
  if (performative == "tellHow") {
    if (!agent.settings().trusts_plans_from(atom_name(m.sender))) {
      agent.host().output(agent, "refused plans from " + std::string(atom_name(m.sender)) +
                                     " (tellHow): not a trusted plan source");
      return;
    }
    std::vector<Term> items =
        m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items) {
      auto plan = plan_from_term(item);
      if (!plan) {
        agent.print("Communication error -- tellHow: " + plan.error().message);
        continue;
      }
      PlanPtr received = *plan;
      if (received->label.has_annots()) {
        auto relabelled = std::make_shared<Plan>(*received);
        relabelled->label = without_sources(received->label);
        received = std::move(relabelled);
      }
      if (auto added = agent.plans().add(received, false, {source}); !added)
        agent.print("Communication error -- tellHow: " + added.error().message);
    }
  } else if (performative == "untellHow") {
    std::vector<Term> items =
        m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items) agent.plans().remove(label_from_term(item), source);
  }
  // askHow: answered with the relevant plans as plan terms (fresh unnamed variables).
  else if (performative == "askHow") {
    std::vector<Term> plans;
    auto trigger = trigger_from_term(m.content);
    if (trigger) {
      // Jason's kqmlPlans: .relevant_plans, then .remove_source_annot; the reply adds the
      // answerer as the source of each plan.
      for (const PlanPtr& p : relevant_plans_of(agent.plans(), *trigger)) {
        Plan answered = *p;
        answered.label = without_sources(p->label);
        plans.push_back(with_unnamed_vars(plan_to_term(answered)));
      }
    }
    send_reply(agent, make_reply(agent, m, "tellHow", Term::list(plans)));
  }
}

}  // namespace teamd
