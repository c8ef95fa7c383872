// The inspector's view of one agent's mind, read between two of its cycles.
#include "mas/mind_snapshot.h"

#include "agent/agent.h"
#include "agent/plan_text.h"
#include "terms/term_print.h"

namespace teamd {

const char* intention_state_name(int state) {
  switch (static_cast<IntentionState>(state)) {
    case IntentionState::running:
      return "running";
    case IntentionState::waiting_event:
      return "waiting_event";
    case IntentionState::waiting_timer:
      return "waiting_timer";
    case IntentionState::waiting_action:
      return "waiting_action";
    case IntentionState::waiting_message:
      return "waiting_message";
    case IntentionState::waiting_condition:
      return "waiting_condition";
    case IntentionState::waiting_join:
      return "waiting_join";
    case IntentionState::waiting_goal_condition:
      return "waiting_goal_condition";
    case IntentionState::suspended:
      return "suspended";
    case IntentionState::done:
      return "done";
  }
  return "unknown";
}

namespace {

std::string mind_file_name(AtomId file) {
  return file == atoms::nil ? std::string() : std::string(atom_name(file));
}

inspect::BeliefView belief_view(const Belief& belief) {
  inspect::BeliefView view;
  const Term& literal = belief.literal;
  view.key = (literal.negated() ? "~" : "") + std::string(atom_name(literal.functor())) + "/" +
             std::to_string(literal.arity());
  view.text = to_string(literal);
  view.rule = belief.is_rule();
  if (view.rule) view.text += " :- " + to_string(belief.body);
  for (const Term& arg : literal.args()) view.args.push_back(to_string(arg));
  static const AtomId source = intern("source");
  if (literal.has_annots())
    for (const Term& annot : list_items(literal.annots()))
      if (annot.is_structure() && annot.functor() == source && annot.arity() == 1)
        view.sources.push_back(to_string(annot.arg(0)));
  return view;
}

// IntendedMeans::current_step() without its tidying of finished blocks (this only reads).
const Step* mind_current_step(const IntendedMeans& means) {
  std::size_t n = means.cursors.size();
  while (n > 1 && means.cursors[n - 1].kind == Cursor::Kind::branch &&
         means.cursors[n - 1].index >= means.cursors[n - 1].body->size())
    --n;
  if (n == 0) return nullptr;
  const Cursor& top = means.cursors[n - 1];
  if (top.index < top.body->size()) return &(*top.body)[top.index];
  if (top.kind == Cursor::Kind::while_loop || top.kind == Cursor::Kind::for_loop)
    return top.control;
  return nullptr;
}

inspect::MeansView means_view(const IntendedMeans& means) {
  inspect::MeansView view;
  view.trigger = to_string(means.trigger);
  view.bindings = jason_unifier_text(means);
  if (means.plan) {
    view.label = to_string(means.plan->label);
    view.plan_file = mind_file_name(means.plan->pos.file);
    view.plan_line = means.plan->pos.line;
    view.plan_text = plan_to_string(*means.plan);
    view.file = view.plan_file;
    view.line = view.plan_line;
  }
  if (const Step* step = mind_current_step(means)) {
    view.step = body_to_string(Body{*step});
    if (step->pos.line != 0) {
      view.file = mind_file_name(step->pos.file);
      view.line = step->pos.line;
    }
  }
  return view;
}

}  // namespace

inspect::MindSnapshot take_mind_snapshot(Agent& agent, const inspect::MindRequest& request,
                                         double mission_ms) {
  inspect::MindSnapshot mind;
  mind.agent = agent.name();
  mind.cycle = agent.cycles_run();
  mind.mission_ms = mission_ms;
  mind.mailbox = agent.queued_messages();
  for (const BeliefPtr& belief : agent.beliefs().all())
    mind.beliefs.push_back(belief_view(*belief));
  for (const Event& event : agent.events()) {
    inspect::EventView view;
    view.trigger = to_string(event.trigger);
    view.internal = event.intention != nullptr;
    view.intention = event.intention ? event.intention->id : 0;
    mind.events.push_back(std::move(view));
  }
  for (const auto& [id, intention] : agent.intentions()) {
    inspect::IntentionView view;
    view.id = id;
    view.state = intention_state_name(static_cast<int>(intention->state));
    for (auto it = intention->stack.rbegin(); it != intention->stack.rend(); ++it)
      view.stack.push_back(means_view(**it));
    mind.intentions.push_back(std::move(view));
  }
  if (request.plans) {
    for (const PlanPtr& plan : agent.plans().all()) {
      inspect::PlanView view;
      view.label = to_string(plan->label);
      view.text = plan_to_string(*plan);
      view.file = mind_file_name(plan->pos.file);
      view.line = plan->pos.line;
      mind.plans.push_back(std::move(view));
    }
  }
  return mind;
}

}  // namespace teamd
