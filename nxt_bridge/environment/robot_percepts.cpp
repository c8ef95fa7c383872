// Robot events and link changes -> the agent's percepts (docs/robots.md, "Percepts"), and the
// MAS's exit when a robot bound with nxt_give_up="exit" is given up.
#include <spdlog/spdlog.h>
#include <teamd/project.h>

#include <cstdio>
#include <type_traits>
#include <utility>
#include <variant>

#include "environment/environment_impl.h"

namespace teamd::nxt {

using percept::lit;
using percept::num;
using percept::str;

// Percept changes go through the runtime (Runtime::add_percept, set_percept): it batches
// them per agent and hands them over at the agent's pace, so a robot flooding its link
// costs a bounded queue and one task per agent cycle. Pose, obstacle, battery, bump, error
// and the link's state are keyed: a newer value replaces the one the agent has not taken.
void NxtEnvironment::Impl::add(Robot& r, const Term& t) {
  if (!stopping_) host_->add_percept(r.b.agent, t);
}
void NxtEnvironment::Impl::remove(Robot& r, const Term& t) {
  if (!stopping_) host_->remove_percept(r.b.agent, t);
}
void NxtEnvironment::Impl::replace(Robot& r, const char* key, const Term& t) {
  if (!stopping_) host_->set_percept(r.b.agent, key, t);
}
void NxtEnvironment::Impl::clear(Robot& r, const char* key) {
  if (!stopping_) host_->clear_percept(r.b.agent, key);
}

// Says once per robot what a legacy robot cannot do.
void NxtEnvironment::Impl::note(Robot& r, const std::string& key, const std::string& text) {
  std::lock_guard lock(mutex_);
  if (!r.notes.insert(key).second) return;
  std::fprintf(stderr, "teamd: nxt %s (legacy robot): %s\n", r.b.name.c_str(), text.c_str());
}

void NxtEnvironment::Impl::on_event(Robot& r, const RobotEvent& e) {
  if (stopping_) return;
  std::visit(
      [&](const auto& ev) {
        using T = std::decay_t<decltype(ev)>;
        if constexpr (std::is_same_v<T, Hello>) {
          spdlog::debug("nxt {}: hello from {} ({}, protocol {}, boot {})", r.b.name, ev.name,
                        ev.role, ev.version, ev.boot);
          auto role = parse_role(ev.role);
          if (r.role && role && *role != *r.role) {
            spdlog::warn("nxt {}: bound as a {} but the robot says it is a {}", r.b.name,
                         role_name(*r.role), ev.role);
          }
        } else if constexpr (std::is_same_v<T, Found>) {
          std::lock_guard lock(mutex_);
          if (!r.found_keys.contains(ev.key)) {
            if (r.found_keys.size() >= r.b.max_found) {
              if (!std::exchange(r.found_cap_reported, true)) {
                std::fprintf(stderr,
                             "teamd: agent %s: robot %s reported more than %zu distinct FOUND keys "
                             "(nxt_max_found); new keys are ignored from now on\n",
                             r.b.agent.c_str(), r.b.name.c_str(), r.b.max_found);
              }
              return;
            }
            r.found_keys.insert(ev.key);
            r.found.push_back(ev);
          }
          add(r, lit("found", {Term::number(ev.key), num(ev.x), num(ev.y),
                               Term::atom(colour_atom_name(ev.colour))}));
        } else if constexpr (std::is_same_v<T, Pose>) {
          std::lock_guard lock(mutex_);
          record_pose(r, ev);
          replace(r, "pose", lit("pose", {num(ev.x), num(ev.y), num(ev.heading)}));
        } else if constexpr (std::is_same_v<T, Obstacle>) {
          std::lock_guard lock(mutex_);
          replace(r, "obstacle", lit("obstacle", {num(ev.distance_cm)}));
        } else if constexpr (std::is_same_v<T, Bump>) {
          std::lock_guard lock(mutex_);
          replace(r, "bump", Term::atom("bump"));
        } else if constexpr (std::is_same_v<T, Battery>) {
          std::lock_guard lock(mutex_);
          replace(r, "battery", lit("battery", {Term::number(ev.millivolts)}));
        } else if constexpr (std::is_same_v<T, SearchEnd>) {
          std::vector<ActionCallback> waiters;
          {
            std::lock_guard lock(mutex_);
            if (!r.search_ended) add(r, Term::atom("search_ended"));
            r.search_ended = true;
            waiters.swap(r.legacy_search_waiters);
          }
          for (auto& w : waiters) w(ActionOutcome{true, "", Term()});
        } else if constexpr (std::is_same_v<T, RobotError>) {
          std::lock_guard lock(mutex_);
          replace(r, "nxt_error", lit("nxt_error", {str(r.b.name), str(ev.text)}));
        }
      },
      e);
}

// body_down(Name, Why)[since(Ms)]: Ms is the mission time (the runtime's clock, real time
// times --speed) at which the bridge saw the link go down; the same for the whole outage
// (a failed attempt or giving up keeps it). The teamwork library's grace check counts the
// member lost only if this same outage is still on when the grace ends and began at least
// the grace before: a link that came back and dropped again meanwhile is a new outage with
// its own time, even when a busy agent perceives both changes at once (issue 14).
Term NxtEnvironment::Impl::body_down_percept(Robot& r, const std::string& why) const {
  static const AtomId since = intern("since");
  if (r.down_since_ms < 0) r.down_since_ms = std::floor(host_->clock().now_ms());
  return with_annots(lit("body_down", {str(r.b.name), str(why)}),
                     Term::list({Term::structure(since, {Term::number(r.down_since_ms)})}));
}

// The link's news in the robot's percepts (under mutex_), then what follows outside the
// lock: the agent told promptly, legacy waiters failed, and on giving up the MAS stopped
// or poked.
void NxtEnvironment::Impl::on_link(Robot& r, const LinkEvent& e) {
  if (stopping_) return;
  std::vector<ActionCallback> fail_waiters;
  bool give_up_exit = false, poke = false;
  {
    std::lock_guard lock(mutex_);
    switch (e.state) {
      case LinkState::connected:
        link_connected(r);
        break;
      case LinkState::disconnected:
        r.state = RobotState::retrying;
        r.failure_reported = true;
        link_down(r, e.reason);
        if (r.b.profile == ProfileKind::legacy) fail_waiters.swap(r.legacy_search_waiters);
        break;
      case LinkState::connect_failed:
        link_connect_failed(r, e);
        break;
      case LinkState::gave_up:
        give_up_exit = link_gave_up(r, e);
        fail_waiters.swap(r.legacy_search_waiters);
        poke = true;
        break;
    }
  }
  after_link_change(r, e, fail_waiters, give_up_exit, poke);
}

// Connected: the outage is over (the next one gets its own time); nxt_connected and the
// neutral body_up (docs/teamwork.md) replace nxt_disconnected and body_down.
void NxtEnvironment::Impl::link_connected(Robot& r) {
  r.state = RobotState::connected;
  clear(r, "nxt_disconnected");
  clear(r, "body_down");
  r.down_since_ms = -1;
  r.failure_reported = false;
  r.connected_percept = true;
  add(r, lit("nxt_connected", {str(r.b.name)}));
  add(r, lit("body_up", {str(r.b.name)}));
}

// Disconnected or given up: nxt_disconnected(Name, Why) and body_down replace the
// connected percepts.
void NxtEnvironment::Impl::link_down(Robot& r, const std::string& why) {
  if (r.connected_percept) remove(r, lit("nxt_connected", {str(r.b.name)}));
  if (r.connected_percept) remove(r, lit("body_up", {str(r.b.name)}));
  r.connected_percept = false;
  replace(r, "nxt_disconnected", lit("nxt_disconnected", {str(r.b.name), str(why)}));
  replace(r, "body_down", body_down_percept(r, why));
}

// A connection attempt failed: logged once, perceived once per outage; retried.
void NxtEnvironment::Impl::link_connect_failed(Robot& r, const LinkEvent& e) {
  r.state = RobotState::retrying;
  if (!r.first_failure_logged) {
    r.first_failure_logged = true;
    std::fprintf(stderr,
                 "teamd: agent %s: cannot reach robot %s at %s: %s; retrying with backoff "
                 "(nxt_retry=%s)\n",
                 r.b.agent.c_str(), r.b.name.c_str(), r.b.url.c_str(), e.reason.c_str(),
                 r.b.retry ? std::to_string(r.b.retry).c_str() : "forever");
  }
  if (!r.failure_reported) {
    r.failure_reported = true;
    replace(r, "nxt_disconnected", lit("nxt_disconnected", {str(r.b.name), str(e.reason)}));
    replace(r, "body_down", body_down_percept(r, e.reason));
  }
}

// The link gave up after nxt_retry attempts: perceived and logged; whether the MAS stops
// (nxt_give_up="exit").
bool NxtEnvironment::Impl::link_gave_up(Robot& r, const LinkEvent& e) {
  r.state = RobotState::gave_up;
  const std::string why =
      "gave up after " + std::to_string(r.b.retry) + " connection attempts: " + e.reason;
  link_down(r, why);
  const bool exit = r.b.exit_on_give_up;
  std::fprintf(stderr, "teamd: agent %s: robot %s (%s) unreachable, %s%s\n", r.b.agent.c_str(),
               r.b.name.c_str(), r.b.url.c_str(), why.c_str(),
               exit ? "; stopping the MAS (nxt_give_up=\"exit\")"
                    : "; its actions fail from now on (nxt_give_up=\"continue\")");
  return exit;
}

void NxtEnvironment::Impl::after_link_change(Robot& r, const LinkEvent& e,
                                             std::vector<ActionCallback>& fail_waiters,
                                             bool give_up_exit, bool poke) {
  // The agent times a grace on these: a change it took late would look like a longer outage.
  if (!stopping_) host_->deliver_promptly(r.b.agent);
  for (auto& w : fail_waiters) {
    w(ActionOutcome{false, "robot " + r.b.name + " disconnected: " + e.reason, Term()});
  }
  if (give_up_exit) {
    // A moment (200 ms real) for the agents to see their failed actions, then exit.
    const int code = o_.give_up_exit_code;
    EnvironmentHost* host = host_;
    host_->schedule_at(host_->clock().now_ms() + 200 * host_->clock().speed(),
                       [host, code] { host->stop(code); });
  } else if (poke) {
    // busy() may have become false: let the runtime look at idleness again.
    host_->schedule_at(host_->clock().now_ms(), [] {});
  }
}

}  // namespace teamd::nxt
