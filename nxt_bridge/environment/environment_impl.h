// Inside NxtEnvironment: one Robot per bound agent and the Impl that the environment's
// files share (nxt_environment.cpp: start, busy, stop; robot_percepts.cpp: robot events and
// link changes -> percepts; robot_actions.cpp: agent actions -> robot commands).
// Session callbacks run on each session's strand; `mutex_` guards the per-robot state that
// execute() (agents' threads) shares with them. Not a public header.
#pragma once

#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "environment/nxt_environment.h"
#include "fake/fake_nxt.h"
#include "session/robot_session.h"

namespace teamd::nxt {

enum class RobotState { connecting, connected, retrying, gave_up, stopped };

struct Robot {
  RobotBinding b;
  std::optional<RobotRole> role;
  std::unique_ptr<FakeNxt> fake;
  std::unique_ptr<RobotSession> session;
  // Guarded by Impl::mutex_.
  RobotState state = RobotState::connecting;
  bool connected_percept = false;
  bool failure_reported = false;  // nxt_disconnected told since the last connect
  bool first_failure_logged = false;
  bool search_ended = false;
  std::set<int> found_keys;        // distinct FOUND keys so far, at most b.max_found
  bool found_cap_reported = false;
  std::optional<Term> pose, obstacle, battery, bump, disconnected, error;
  std::optional<Term> body_down;  // the environment-neutral body_down(Name, Why) beside nxt_disconnected
  // Percept changes not yet taken by the agent, in order (true: add), and where the pending
  // add of each replaced slot's value is: a newer value overwrites it there (see deliver()).
  std::vector<std::pair<bool, Term>> outbox;
  std::map<const std::optional<Term>*, std::size_t> pending_slot_add;
  bool delivery_posted = false;
  std::set<std::string> notes;  // "does without" notes, said once each
  std::vector<ActionCallback> legacy_search_waiters;
  // Robot commands the agent's actions sent, and how they ended (the exit report).
  std::size_t commands = 0, commands_done = 0, commands_failed = 0;
};

namespace percept {
inline Term str(const std::string& s) { return Term::string(s); }
inline Term num(double v) { return Term::number(std::round(v * 10) / 10); }
inline Term lit(const char* f, std::vector<Term> args) { return Term::structure(intern(f), std::move(args)); }
}  // namespace percept

struct NxtEnvironment::Impl : std::enable_shared_from_this<Impl> {
  explicit Impl(NxtEnvironmentOptions o) : o_(std::move(o)) {}

  NxtEnvironmentOptions o_;
  Runtime* runtime_ = nullptr;
  std::unique_ptr<Environment> other_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::map<std::string, Robot*> by_agent_;
  mutable std::mutex mutex_;
  std::atomic<bool> stopping_{false}, stopped_{false}, started_{false};

  // nxt_environment.cpp
  void start(Runtime& runtime);
  bool busy() const;
  void stop();
  void write_svg();
  void report();

  // robot_percepts.cpp. Percept changes are made under mutex_ and reach the agent through
  // the robot's outbox (queue_percept, deliver).
  static constexpr std::size_t max_agent_events_for_percepts = 1000;
  void add(Robot& r, const Term& t);
  void remove(Robot& r, const Term& t);
  void replace(Robot& r, std::optional<Term>& slot, const Term& t);
  void clear(Robot& r, std::optional<Term>& slot);
  void queue_percept(Robot& r, bool add, const Term& t);
  void post_delivery(Robot& r);
  void deliver(Robot& r, Agent& agent);
  void note(Robot& r, const std::string& key, const std::string& text);
  void on_event(Robot& r, const RobotEvent& e);
  void on_link(Robot& r, const LinkEvent& e);
  Term body_down_percept(const Robot& r, const std::string& why) const;  // with since(Ms)

  // robot_actions.cpp
  void execute(const std::string& agent, const Term& action, ActionCallback done);
  void send(Robot& r, Command c, ActionCallback done);
};

}  // namespace teamd::nxt
