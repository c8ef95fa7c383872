// tellHow / untellHow / askHow: plans sent as text between agents, parsed by the receiver.
#include "agent/communication.h"
#include "agent/plan_text.h"
#include "terms/term_print.h"

namespace teamd {

void handle_plan_performative(Agent& agent, const Message& m) {
  const std::string_view performative = atom_name(m.performative);
  const Term source = Term::structure(atoms::source, {Term::atom(m.sender)});
  if (performative == "tellHow") {
    if (!agent.settings().trusts_plans_from(atom_name(m.sender))) {
      agent.host().output(agent, "refused plans from " + std::string(atom_name(m.sender)) +
                                     " (tellHow): not a trusted plan source");
      return;
    }
    std::vector<Term> items = m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items) {
      auto plan = plan_from_term(item);
      if (!plan) {
        agent.print("Communication error -- tellHow: " + plan.error().message);
        continue;
      }
      if (auto added = agent.plans().add(*plan, false, {source}); !added)
        agent.print("Communication error -- tellHow: " + added.error().message);
    }
  } else if (performative == "untellHow") {
    std::vector<Term> items = m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items) agent.plans().remove(label_from_term(item), source);
  }
  // askHow: answered with the text of the relevant plans.
  else if (performative == "askHow") {
    std::vector<Term> texts;
    auto trigger = trigger_from_term(m.content);
    if (trigger) {
      for (const PlanPtr& p : agent.plans().candidates(*trigger)) {
        // A generated label (p__N) names the plan only here: the asker generates its own
        // (else it clashes with the asker's p__N and the plan is refused).
        const bool generated = p->label.is_literal() && atom_name(p->label.functor()).starts_with("p__");
        if (!generated) {
          texts.push_back(Term::string(plan_to_string(*p)));
          continue;
        }
        Plan unlabelled = *p;
        unlabelled.label = Term();
        texts.push_back(Term::string((p->atomic ? "@[atomic] " : "") + plan_to_string(unlabelled)));
      }
    }
    send_reply(agent, make_reply(agent, m, "tellHow", Term::list(texts)));
  }
}

}  // namespace teamd
