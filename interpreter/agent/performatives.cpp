// The receiver's side of each performative: tell untell achieve unachieve askOne askAll
// tellHow untellHow askHow signal. An agent's own +!kqml_received plans take precedence.
#include <memory>

#include "agent/communication.h"
#include "agent/reasoning_cycle.h"
#include "logic/unify.h"
#include "terms/rule_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term source_of(AtomId agent) { return Term::structure(atoms::source, {Term::atom(agent)}); }

Term with_source(const Term& literal, AtomId sender) {
  return with_annots(literal, add_annot(literal.annots(), source_of(sender)));
}

Term kqml_event_literal(const Message& m) {
  return Term::structure(intern("kqml_received"),
                         {Term::atom(m.sender), Term::atom(m.performative), m.content,
                          Term::atom(m.id)});
}

// A plan built in code: +!kqml_received(S, askOne, C, M) <- ?C; .send(S, tell, C, M).
// and its failure plan, which answers `untell` (the asker then gets `false`).
PlanPtr ask_by_test_goal_plan(bool failure_plan) {
  auto plan = std::make_shared<Plan>();
  const Term s = Term::var(0, intern("S")), c = Term::var(1, intern("C")), m = Term::var(2, intern("M"));
  plan->label = Term::atom(failure_plan ? "kqml_ask_one_failed" : "kqml_ask_one");
  plan->trigger = Trigger{failure_plan ? TriggerOp::remove : TriggerOp::add, TriggerType::achieve,
                          Term::structure(intern("kqml_received"), {s, Term::atom("askOne"), c, m})};
  plan->context = Term::atom(atoms::true_);
  auto body = std::make_shared<Body>();
  if (!failure_plan) body->push_back(Step{StepKind::test, c, {}, nullptr, {}});
  body->push_back(Step{StepKind::internal_action,
                       Term::structure(intern(".send"),
                                       {s, Term::atom(failure_plan ? "untell" : "tell"), c, m}),
                       {}, nullptr, {}});
  plan->body = body;
  plan->var_count = 3;
  return plan;
}

bool has_applicable_user_plan(Agent& agent, const Trigger& trigger) {
  bool relevant = false;
  return ReasoningCycle(agent).select_option(Event{trigger, nullptr, false, {}}, relevant).has_value();
}

// The beliefs and rules answering `question` (the first, or all), each without
// source(self): the question's annotations must be among the answer's, the rest are kept.
std::vector<Term> belief_answers(Agent& agent, const Term& question, bool all) {
  std::vector<Term> found;
  if (!question.is_literal()) return found;
  const std::uint32_t tail_index = var_span(question);
  const Term pattern = with_annots(
      question, Term::list(list_items(question.annots()), Term::var(tail_index, intern("LA"))));
  Bindings env;
  env.allocate(tail_index + 1);
  Query q(agent, env, pattern, 0, agent.settings().query_limits);
  while (q.next()) {
    const Term answer = resolve(pattern, 0, env);
    Term annots;
    for (const Term& a : list_items(answer.annots())) {
      const bool self = a.is_structure() && a.functor() == atoms::source && a.arity() == 1 &&
                        a.arg(0).is_atom() && a.arg(0).atom_id() == atoms::self;
      if (!self) annots = add_annot(annots, a);
    }
    found.push_back(with_annots(answer, annots));
    if (!all) break;
  }
  return found;
}

void ask_one(Agent& agent, const Message& m) {
  const std::vector<Term> found = belief_answers(agent, m.content, false);
  if (!found.empty()) {
    send_reply(agent, make_reply(agent, m, "tell", found.front()));
    return;
  }
  if (m.content.is_literal() &&
      agent.plans().has_candidates(TriggerOp::add, TriggerType::test, m.content)) {
    static const PlanPtr ask = ask_by_test_goal_plan(false);
    static const PlanPtr failed = ask_by_test_goal_plan(true);
    if (agent.plans().candidates(ask->trigger).empty()) {
      agent.plans().add(ask);
      agent.plans().add(failed);
    }
    agent.add_external_event(Trigger{TriggerOp::add, TriggerType::achieve, kqml_event_literal(m)});
    return;
  }
  send_reply(agent, make_reply(agent, m, "untell", m.content));
}

void ask_all(Agent& agent, const Message& m) {
  const std::vector<Term> found = belief_answers(agent, m.content, true);
  send_reply(agent, make_reply(agent, m, "tell", Term::list(found)));
}

void tell(Agent& agent, const Message& m) {
  std::vector<Term> items = m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
  for (const Term& item : items) {
    if (!item.is_literal() || (!item.is_ground() && !is_rule_term(item))) continue;  // {h :- b}: a rule
    agent.add_belief(with_source(item, m.sender), BeliefBase::Where::front, nullptr);
  }
}

}  // namespace

void handle_performative(Agent& agent, const Message& m) {
  const std::string_view performative = atom_name(m.performative);
  // Only an agent with +!kqml_received plans needs the event (its literal interns the
  // message id as an atom: building it for every message grew the atom table forever).
  static const Term any_kqml_received =
      Term::structure(intern("kqml_received"), {Term(), Term(), Term(), Term()});
  if (agent.plans().has_candidates(TriggerOp::add, TriggerType::achieve, any_kqml_received)) {
    const Trigger kqml{TriggerOp::add, TriggerType::achieve, kqml_event_literal(m)};
    if (has_applicable_user_plan(agent, kqml) &&
        !(agent.plans().candidates(kqml).front()->label.functor() == intern("kqml_ask_one"))) {
      agent.add_external_event(kqml);
      return;
    }
  }
  if (performative == "tell") {
    tell(agent, m);
  } else if (performative == "untell") {
    std::vector<Term> items = m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items)
      if (item.is_literal()) agent.remove_belief(with_source(item, m.sender), nullptr);
  } else if (performative == "achieve") {
    std::vector<Term> items = m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items)
      if (item.is_literal())
        agent.add_external_event(Trigger{TriggerOp::add, TriggerType::achieve, with_source(item, m.sender)});
  } else if (performative == "unachieve") {
    agent.drop_goal(m.content, Agent::DropMode::drop);
  } else if (performative == "askOne") {
    ask_one(agent, m);
  } else if (performative == "askAll") {
    ask_all(agent, m);
  } else if (performative == "signal") {
    if (m.content.is_literal()) {
      Term literal = with_source(m.content, m.sender);
      literal = with_annots(literal, add_annot(literal.annots(), Term::atom("signal")));
      agent.add_external_event(Trigger{TriggerOp::add, TriggerType::belief, literal});
    }
  } else if (performative == "tellHow" || performative == "untellHow" || performative == "askHow") {
    handle_plan_performative(agent, m);
  } else {
    agent.print("Communication error -- unknown performative " + std::string(performative) +
                " in a message from " + std::string(atom_name(m.sender)));
  }
}

}  // namespace teamd
