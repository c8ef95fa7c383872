// What an internal action may touch of the agent that runs it (IaCall::agent()): its beliefs
// and plans, its events, goals and intentions (suspend, resume, drop), its messages and
// output, and the MAS's services it needs (clock, timers, agents, directory facilitator).
// A view over Agent, which actions never see; one per agent, valid while the agent lives.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "agent/agent_settings.h"
#include "agent/cycle_state.h"
#include "agent/event.h"
#include "agent/intention.h"
#include "agent/lazy_deque.h"
#include "agent/message.h"
#include "agent/plan_library.h"
#include "logic/belief_base.h"
#include "util/clock.h"
#include "util/expected.h"
#include "util/java_random.h"

namespace teamd {

class Agent;

// How .succeed_goal, .fail_goal and .drop_desire end the goals they match.
enum class DropMode { succeed, fail, drop };

class ActionContext {
 public:
  explicit ActionContext(Agent& agent) : agent_(agent) {}
  ActionContext(const ActionContext&) = delete;
  ActionContext& operator=(const ActionContext&) = delete;

  // ---- who it is ----
  const std::string& name() const;
  AtomId name_atom() const;
  const AgentSettings& settings() const;
  bool stopped() const;  // the agent was killed or the MAS stops: generators end

  // ---- beliefs and plans ----
  BeliefBase& beliefs();
  PlanLibrary& plans();
  // With their events (external when `intention` is null); whether anything changed.
  bool add_belief(const Term& literal, BeliefBase::Where where, const IntentionPtr& intention);
  bool remove_belief(const Term& literal, const IntentionPtr& intention);
  // The query host, for formulas evaluated by an action (.findall, .count).
  QueryHost& query_host();

  // ---- events ----
  LazyDeque<Event>& events();
  std::vector<Event>& suspended_events();  // put aside by .suspend(G) until .resume(G)
  void push_event(Event event);
  std::uint64_t event_sequence() const;
  void add_external_event(Trigger trigger);

  // ---- goals and intentions (Agent's of the same names) ----
  Intention* current_intention();
  IntentionPtr find_intention(std::uint64_t id);
  const std::map<std::uint64_t, IntentionPtr>& intentions() const;
  std::uint64_t suspend(Intention& intention, IntentionState why, const Term& reason = Term());
  void resume(std::uint64_t intention_id, std::uint64_t token,
              std::function<bool(IntendedMeans&)> on_resume = nullptr);
  void requeue(const IntentionPtr& intention);
  // .wait(+Event) and .wait(Formula): checked after every cycle; on timeout, time_out_wait.
  void add_conditional_wait(ConditionalWait wait);
  void time_out_wait(std::uint64_t intention_id, std::uint64_t token);
  int drop_goal(const Term& goal, DropMode mode, const Term& fail_annots = Term());
  void drop_intention(const IntentionPtr& intention);
  void succeed_means(const IntentionPtr& intention, std::size_t depth);
  void goal_state(const Trigger& goal, std::string_view state, const Term& reason = Term());

  // ---- messages ----
  Expected<bool> send(const Message& message);
  std::uint64_t next_message_number();
  void register_ask(const std::string& message_id, PendingAsk ask);
  bool answer_ask(const std::string& message_id, const Term& answer);
  std::vector<std::string> agent_names() const;
  std::vector<AtomId> agent_atoms() const;

  // ---- output and randomness ----
  void print(std::string_view line);       // one "[name] line"
  void print_text(std::string_view text);  // as it is, no prefix or newline (verbose=0)
  JavaRandom& rng();                       // .random and math.random: java.util.Random's
  double random_unit();

  // ---- the MAS's services ----
  const Clock& clock() const;
  // Runs `task` on the agent's thread once mission time `delay_ms` has passed.
  void after(double delay_ms, std::function<void(ActionContext&)> task);
  std::string project_folder() const;  // relative file names are read from it
  void stop_mas_after(int exit_code, double deadline_ms);
  Expected<std::string> create_agent(const std::string& name, const std::string& source);
  Expected<std::string> clone_agent(const std::string& name);
  bool kill_agent(const std::string& name);
  void df_register(const std::string& service);
  void df_deregister(const std::string& service);
  std::vector<std::string> df_search(const std::string& service) const;
  void df_subscribe(const std::string& service);

 private:
  Agent& agent_;
};

}  // namespace teamd
