// ActionContext's members: each the Agent service or AgentHost call of the same name, with
// the agent filled in where the host asks for it.
#include "agent/action_context.h"

#include "agent/agent.h"

namespace teamd {

const std::string& ActionContext::name() const { return agent_.name(); }
AtomId ActionContext::name_atom() const { return agent_.name_atom(); }
const AgentSettings& ActionContext::settings() const { return agent_.settings(); }
bool ActionContext::stopped() const { return agent_.stopped(); }

BeliefBase& ActionContext::beliefs() { return agent_.beliefs(); }
PlanLibrary& ActionContext::plans() { return agent_.plans(); }
bool ActionContext::add_belief(const Term& literal, BeliefBase::Where where,
                               const IntentionPtr& intention) {
  return agent_.add_belief(literal, where, intention);
}
bool ActionContext::remove_belief(const Term& literal, const IntentionPtr& intention) {
  return agent_.remove_belief(literal, intention);
}
QueryHost& ActionContext::query_host() { return agent_; }

LazyDeque<Event>& ActionContext::events() { return agent_.events(); }
std::vector<Event>& ActionContext::suspended_events() { return agent_.suspended_events(); }
void ActionContext::push_event(Event event) { agent_.push_event(std::move(event)); }
std::uint64_t ActionContext::event_sequence() const { return agent_.event_sequence(); }
void ActionContext::add_external_event(Trigger trigger) {
  agent_.add_external_event(std::move(trigger));
}

Intention* ActionContext::current_intention() { return agent_.current_intention(); }
IntentionPtr ActionContext::find_intention(std::uint64_t id) { return agent_.find_intention(id); }
const std::map<std::uint64_t, IntentionPtr>& ActionContext::intentions() const {
  return agent_.intentions();
}
std::uint64_t ActionContext::suspend(Intention& intention, IntentionState why, const Term& reason) {
  return agent_.suspend(intention, why, reason);
}
void ActionContext::resume(std::uint64_t intention_id, std::uint64_t token,
                           std::function<bool(IntendedMeans&)> on_resume) {
  agent_.resume(intention_id, token, std::move(on_resume));
}
void ActionContext::requeue(const IntentionPtr& intention) { agent_.requeue(intention); }
void ActionContext::add_conditional_wait(ConditionalWait wait) {
  agent_.add_conditional_wait(std::move(wait));
}
void ActionContext::time_out_wait(std::uint64_t intention_id, std::uint64_t token) {
  agent_.time_out_wait(intention_id, token);
}
int ActionContext::drop_goal(const Term& goal, DropMode mode, const Term& fail_annots) {
  return agent_.drop_goal(goal, mode, fail_annots);
}
void ActionContext::drop_intention(const IntentionPtr& intention) {
  agent_.drop_intention(intention);
}
void ActionContext::succeed_means(const IntentionPtr& intention, std::size_t depth) {
  agent_.succeed_means(intention, depth);
}
void ActionContext::goal_state(const Trigger& goal, std::string_view state, const Term& reason) {
  agent_.goal_state(goal, state, reason);
}

Expected<bool> ActionContext::send(const Message& message) { return agent_.host().send(message); }
std::uint64_t ActionContext::next_message_number() { return agent_.host().next_message_number(); }
void ActionContext::register_ask(const std::string& message_id, PendingAsk ask) {
  agent_.register_ask(message_id, ask);
}
bool ActionContext::answer_ask(const std::string& message_id, const Term& answer) {
  return agent_.answer_ask(message_id, answer);
}
std::vector<std::string> ActionContext::agent_names() const { return agent_.host().agent_names(); }
std::vector<AtomId> ActionContext::agent_atoms() const { return agent_.host().agent_atoms(); }

void ActionContext::print(std::string_view line) { agent_.print(line); }
void ActionContext::print_text(std::string_view text) { agent_.host().output_text(agent_, text); }
JavaRandom& ActionContext::rng() { return agent_.rng(); }
double ActionContext::random_unit() { return agent_.random_unit(); }

const Clock& ActionContext::clock() const { return agent_.host().clock(); }
void ActionContext::after(double delay_ms, std::function<void(ActionContext&)> task) {
  agent_.host().after(agent_, delay_ms,
                      [task = std::move(task)](Agent& agent) { task(agent.action_context()); });
}
std::string ActionContext::project_folder() const { return agent_.host().project_folder(); }
void ActionContext::stop_mas_after(int exit_code, double deadline_ms) {
  agent_.host().stop_mas_after(exit_code, deadline_ms);
}
Expected<std::string> ActionContext::create_agent(const std::string& name,
                                                  const std::string& source) {
  return agent_.host().create_agent(name, source, agent_);
}
Expected<std::string> ActionContext::clone_agent(const std::string& name) {
  return agent_.host().clone_agent(agent_, name);
}
bool ActionContext::kill_agent(const std::string& name) { return agent_.host().kill_agent(name); }
void ActionContext::df_register(const std::string& service) {
  agent_.host().df_register(agent_.name(), service);
}
void ActionContext::df_deregister(const std::string& service) {
  agent_.host().df_deregister(agent_.name(), service);
}
std::vector<std::string> ActionContext::df_search(const std::string& service) const {
  return agent_.host().df_search(service);
}
void ActionContext::df_subscribe(const std::string& service) {
  agent_.host().df_subscribe(agent_.name(), service);
}

}  // namespace teamd
