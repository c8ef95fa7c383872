// The receiver's side of each performative: tell untell achieve unachieve askOne askAll
// tellHow untellHow askHow signal. An agent's own +!kqml_received plans take precedence.
#include <memory>

#include "agent/communication.h"
#include "agent/plan_text.h"
#include "agent/reasoning_cycle.h"
#include "logic/unify.h"
#include "terms/rule_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

// Jason names the sender `self` in what an agent tells, asks or achieves of itself.
AtomId sender_of(const Agent& agent, const Message& m) {
  return m.sender == agent.name_atom() ? atoms::self : m.sender;
}

// As Jason's add_nested_source: the content's own sources go under source(Sender).
Term with_source(const Term& literal, AtomId sender) { return add_nested_source(literal, sender); }

Term kqml_event_literal(const Agent& agent, const Message& m) {
  return Term::structure(
      intern("kqml_received"),
      {Term::atom(sender_of(agent, m)), Term::atom(m.performative), m.content, Term::atom(m.id)});
}

// A plan built in code: +!kqml_received(S, askOne, C, M) <- ?C; .send(S, tell, C, M).
// and its failure plan, which answers `untell` (the asker then gets `false`).
PlanPtr ask_by_test_goal_plan(bool failure_plan) {
  auto plan = std::make_shared<Plan>();
  const Term s = Term::var(0, intern("S")), c = Term::var(1, intern("C")),
             m = Term::var(2, intern("M"));
  plan->label = Term::atom(failure_plan ? "kqml_ask_one_failed" : "kqml_ask_one");
  plan->trigger =
      Trigger{failure_plan ? TriggerOp::remove : TriggerOp::add, TriggerType::achieve,
              Term::structure(intern("kqml_received"), {s, Term::atom("askOne"), c, m})};
  plan->context = Term::atom(atoms::true_);
  auto body = std::make_shared<Body>();
  if (!failure_plan) body->push_back(Step{StepKind::test, c, {}, nullptr, {}});
  body->push_back(Step{
      StepKind::internal_action,
      Term::structure(intern(".send"), {s, Term::atom(failure_plan ? "untell" : "tell"), c, m}),
      {},
      nullptr,
      {}});
  plan->body = body;
  plan->var_count = 3;
  return plan;
}

// Whether the agent's own +!kqml_received plans take the message (the plan the event would
// select is one of them, not teamd's built-in askOne plans): Jason's default kqml plans come
// after the agent's, so they answer whatever the agent's plans do not match.
bool has_applicable_user_plan(Agent& agent, const Trigger& trigger) {
  static const AtomId ask = intern("kqml_ask_one"), ask_failed = intern("kqml_ask_one_failed");
  bool relevant = false;
  auto option = ReasoningCycle(agent).select_option(Event{trigger, nullptr, false, {}}, relevant);
  if (!option) return false;
  const AtomId label = option->plan->label.functor();
  return label != ask && label != ask_failed;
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
    // Added once, after the agent's own +!kqml_received plans (as Jason's kqmlPlans.asl
    // comes after the agent's source): a user plan for another content must not hide them.
    bool installed = false;
    for (const PlanPtr& p : agent.plans().candidates(ask->trigger))
      installed = installed || p->label.functor() == ask->label.functor();
    if (!installed) {
      agent.plans().add(ask);
      agent.plans().add(failed);
    }
    agent.add_external_event(
        Trigger{TriggerOp::add, TriggerType::achieve, kqml_event_literal(agent, m)});
    return;
  }
  send_reply(agent, make_reply(agent, m, "untell", m.content));
}

void ask_all(Agent& agent, const Message& m) {
  const std::vector<Term> found = belief_answers(agent, m.content, true);
  send_reply(agent, make_reply(agent, m, "tell", Term::list(found)));
}

// Jason's kqmlPlans.asl for a list told, or asked to be achieved: one intention of its own
// adds the items one at a time (each belief with a new focus, `++`, each goal as `!!`), so
// the agent's other intentions take their steps in between, as in Jason (tell [w(1), w(2)]
// then prints `w 1` after the steps another intention takes in those cycles).
const std::vector<PlanPtr>& kqml_list_plans() {
  static const std::vector<PlanPtr> plans = [] {
    static constexpr const char* texts[] = {
        "@kqmlReceivedTellList +!kqml_received(Sender, tell, Content, _) : .list(Content) "
        "<- !add_all_kqml_received(Sender, Content).",
        "@kqmlReceivedTellList1 +!add_all_kqml_received(_, []).",
        "@kqmlReceivedTellList2 +!add_all_kqml_received(Sender, [H | T]) : .literal(H) & "
        ".ground(H) "
        "<- .add_nested_source(H, Sender, CA); ++CA; !add_all_kqml_received(Sender, T).",
        "@kqmlReceivedTellList3 +!add_all_kqml_received(Sender, [_ | T]) <- "
        "!add_all_kqml_received(Sender, T).",
        "@kqmlReceivedAchieveList +!kqml_received(Sender, achieve, Content, _) : .list(Content) "
        "<- !add_all_kqml_achieve(Sender, Content).",
        "@kqmlReceivedAchieveList1 +!add_all_kqml_achieve(_, []).",
        "@kqmlReceivedAchieveList2 +!add_all_kqml_achieve(Sender, [H | T]) "
        "<- .add_nested_source(H, Sender, CA); !!CA; !add_all_kqml_achieve(Sender, T).",
    };
    std::vector<PlanPtr> out;
    for (const char* text : texts)
      if (auto plan = plan_from_term(Term::string(text))) out.push_back(*plan);
    return out;
  }();
  return plans;
}

// Adds those plans once, after the agent's own (as Jason's kqmlPlans.asl comes after the
// agent's source), and queues the message's +!kqml_received event for them.
void handle_list_by_kqml_plans(Agent& agent, const Message& m) {
  const std::vector<PlanPtr>& plans = kqml_list_plans();
  if (plans.empty()) return;
  bool installed = false;
  for (const PlanPtr& p : agent.plans().candidates(plans.front()->trigger))
    installed = installed || p->label.functor() == plans.front()->label.functor();
  if (!installed)
    for (const PlanPtr& p : plans) agent.plans().add(p);
  agent.add_external_event(
      Trigger{TriggerOp::add, TriggerType::achieve, kqml_event_literal(agent, m)});
}

void tell(Agent& agent, const Message& m) {
  if (m.content.is_cons()) {
    handle_list_by_kqml_plans(agent, m);
    return;
  }
  std::vector<Term> items =
      m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
  for (const Term& item : items) {
    if (!item.is_literal() || (!item.is_ground() && !is_rule_term(item)))
      continue;  // {h :- b}: a rule
    agent.add_belief(with_source(item, sender_of(agent, m)), BeliefBase::Where::front, nullptr);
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
    const Trigger kqml{TriggerOp::add, TriggerType::achieve, kqml_event_literal(agent, m)};
    if (has_applicable_user_plan(agent, kqml)) {
      agent.add_external_event(kqml);
      return;
    }
  }
  if (performative == "tell") {
    tell(agent, m);
  } else if (performative == "untell") {
    std::vector<Term> items =
        m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items)
      if (item.is_literal()) agent.remove_belief(with_source(item, sender_of(agent, m)), nullptr);
  } else if (performative == "achieve" && m.content.is_cons()) {
    handle_list_by_kqml_plans(agent, m);
  } else if (performative == "achieve") {
    std::vector<Term> items =
        m.content.is_list() ? list_items(m.content) : std::vector<Term>{m.content};
    for (const Term& item : items)
      if (item.is_literal())
        agent.add_external_event(
            Trigger{TriggerOp::add, TriggerType::achieve, with_source(item, sender_of(agent, m))});
  } else if (performative == "unachieve") {
    agent.drop_goal(m.content, Agent::DropMode::drop);
  } else if (performative == "askOne") {
    ask_one(agent, m);
  } else if (performative == "askAll") {
    ask_all(agent, m);
  } else if (performative == "signal") {
    if (m.content.is_literal()) {
      Term literal = with_source(m.content, sender_of(agent, m));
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
