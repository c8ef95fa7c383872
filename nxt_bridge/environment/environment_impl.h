// Inside NxtEnvironment: one Robot per bound agent and the Impl that the environment's
// files share (nxt_environment.cpp: start, busy, stop; robot_percepts.cpp: robot events and
// link changes -> percepts; robot_actions.cpp: agent actions -> robot commands).
// Session callbacks run on each session's strand; `mutex_` guards the per-robot state that
// execute() (agents' threads) shares with them. Not a public header.
#pragma once

#include <teamd/nxt_environment.h>

#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "environment/robot_binding.h"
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
  double down_since_ms =
      -1;  // mission time the current outage began (body_down's since), -1 while up
  bool first_failure_logged = false;
  bool search_ended = false;
  std::set<int> found_keys;  // distinct FOUND keys so far, at most b.max_found
  bool found_cap_reported = false;
  std::set<std::string> notes;  // "does without" notes, said once each
  std::vector<ActionCallback> legacy_search_waiters;
  // Robot commands the agent's actions sent, and how they ended (the exit report).
  std::size_t commands = 0, commands_done = 0, commands_failed = 0;
  // What the robot reported of its place, for the inspector (environment/robot_status.h).
  std::optional<Pose> pose;
  std::vector<Pose> track;   // at most robot_track_points, thinned by half when full
  std::vector<Found> found;  // first report of each key
};
inline constexpr std::size_t robot_track_points = 2000;

namespace percept {
inline Term str(const std::string& s) { return Term::string(s); }
inline Term num(double v) { return Term::number(std::round(v * 10) / 10); }
inline Term lit(const char* f, std::vector<Term> args) {
  return Term::structure(intern(f), std::move(args));
}
}  // namespace percept

struct NxtEnvironment::Impl : std::enable_shared_from_this<Impl> {
  explicit Impl(NxtEnvironmentOptions o) : o_(std::move(o)) {}

  NxtEnvironmentOptions o_;
  EnvironmentHost* host_ = nullptr;
  std::unique_ptr<Environment> other_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::map<std::string, Robot*> by_agent_;
  mutable std::mutex mutex_;
  std::atomic<bool> stopping_{false}, stopped_{false}, started_{false};

  // nxt_environment.cpp
  void start(EnvironmentHost& host);
  void make_other_environment();
  SessionOptions session_options(const Robot& r) const;
  bool make_fake(Robot& r, std::size_t index, const std::optional<Arena>& arena,
                 SessionOptions& so);
  void connect(Robot& r);
  bool busy() const;
  void stop();
  void write_svg();
  void report();
  // Robot frames received and sent over every link; kept when stop() ends the sessions.
  std::pair<std::uint64_t, std::uint64_t> frame_totals() const;
  std::pair<std::uint64_t, std::uint64_t> final_frames_{0, 0};

  // robot_percepts.cpp. Percept changes go through the runtime's percept API (batched and
  // back-pressured there); keyed ones ("pose") have one value at a time.
  void add(Robot& r, const Term& t);
  void remove(Robot& r, const Term& t);
  void replace(Robot& r, const char* key, const Term& t);
  void clear(Robot& r, const char* key);
  void note(Robot& r, const std::string& key, const std::string& text);
  void on_event(Robot& r, const RobotEvent& e);
  void on_link(Robot& r, const LinkEvent& e);
  // on_link's parts by link state (under mutex_) and what follows outside the lock.
  void link_connected(Robot& r);
  void link_down(Robot& r, const std::string& why);
  void link_connect_failed(Robot& r, const LinkEvent& e);
  bool link_gave_up(Robot& r, const LinkEvent& e);
  void after_link_change(Robot& r, const LinkEvent& e, std::vector<ActionCallback>& fail_waiters,
                         bool give_up_exit, bool poke);
  Term body_down_percept(Robot& r, const std::string& why) const;  // with since(Ms)
  static void record_pose(Robot& r, const Pose& pose);             // robot_status.cpp; under mutex_

  // robot_actions.cpp
  void execute(const std::string& agent, const Term& action, ActionCallback done);
  void send(Robot& r, Command c, ActionCallback done);
};

}  // namespace teamd::nxt
