// Robot events and link changes -> the agent's percepts (docs/robots.md, "Percepts"), and the
// MAS's exit when a robot bound with nxt_give_up="exit" is given up.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <type_traits>
#include <utility>
#include <variant>

#include "agent/agent.h"
#include "environment/environment_impl.h"
#include "mas/runtime.h"

namespace teamd::nxt {

using percept::lit;
using percept::num;
using percept::str;

// Percept changes go to the robot's outbox (under mutex_) and reach the agent in order, in
// one task at a time, taken only while the agent's event queue is short. A value replacing
// one the agent has not taken yet (a pose after a pose) overwrites it in the outbox. So a
// robot flooding its link costs a bounded outbox and one task per agent cycle, and its
// agent sees the latest reports at its own pace, as Jason perceives the current state
// each cycle; the agent's turns stay short and no other agent waits behind them.
void NxtEnvironment::Impl::add(Robot& r, const Term& t) { queue_percept(r, true, t); }
void NxtEnvironment::Impl::remove(Robot& r, const Term& t) { queue_percept(r, false, t); }

void NxtEnvironment::Impl::replace(Robot& r, std::optional<Term>& slot, const Term& t) {
  auto pending = r.pending_slot_add.find(&slot);
  if (pending != r.pending_slot_add.end()) {
    r.outbox[pending->second].second = t;  // the agent never saw the previous value
    slot = t;
    return;
  }
  if (slot) remove(r, *slot);
  slot = t;
  add(r, t);
  if (!r.outbox.empty()) r.pending_slot_add[&slot] = r.outbox.size() - 1;
}

void NxtEnvironment::Impl::clear(Robot& r, std::optional<Term>& slot) {
  if (!slot) return;
  remove(r, *slot);
  slot.reset();
  r.pending_slot_add.erase(&slot);
}

void NxtEnvironment::Impl::queue_percept(Robot& r, bool add, const Term& t) {
  if (stopping_) return;
  r.outbox.emplace_back(add, t);
  if (r.delivery_posted) return;
  r.delivery_posted = true;
  post_delivery(r);
}

void NxtEnvironment::Impl::post_delivery(Robot& r) {
  runtime_->post_to_agent(r.b.agent, [weak = weak_from_this(), robot = &r](Agent& a) {
    if (auto self = weak.lock()) self->deliver(*robot, a);
  });
}

namespace {

// A change of the link's state (nxt_connected, body_down ...), as opposed to a report.
bool link_change_in(const std::vector<std::pair<bool, Term>>& outbox) {
  static const AtomId names[] = {intern("nxt_connected"), intern("nxt_disconnected"), intern("body_up"),
                                 intern("body_down")};
  for (const auto& change : outbox)
    for (AtomId name : names)
      if (change.second.functor() == name) return true;
  return false;
}

}  // namespace

// On the agent's thread. Held back while the agent has many events queued, except a link
// change: the agent's timers (the teamwork library's link_grace) must not overtake it, or a
// link already back would still look down to the agent when its grace ends.
void NxtEnvironment::Impl::deliver(Robot& r, Agent& a) {
  std::vector<std::pair<bool, Term>> changes;
  {
    std::lock_guard lock(mutex_);
    if (a.events().size() > max_agent_events_for_percepts && !link_change_in(r.outbox)) {
      a.post_task([weak = weak_from_this(), robot = &r](Agent& again) {  // next cycle
        if (auto self = weak.lock()) self->deliver(*robot, again);
      });
      return;
    }
    changes.swap(r.outbox);
    r.pending_slot_add.clear();
    r.delivery_posted = false;
  }
  const Term source = Term::structure(atoms::source, {Term::atom(atoms::percept)});
  for (const auto& [adding, literal] : changes) {
    const Term percept = with_annots(literal, add_annot(literal.annots(), source));
    if (adding) {
      a.add_belief(percept, BeliefBase::Where::back, nullptr);
    } else {
      a.remove_belief(percept, nullptr);
    }
  }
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
          spdlog::debug("nxt {}: hello from {} ({}, protocol {}, boot {})", r.b.name, ev.name, ev.role,
                       ev.version, ev.boot);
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
          }
          add(r, lit("found", {Term::number(ev.key), num(ev.x), num(ev.y),
                               Term::atom(colour_atom_name(ev.colour))}));
        } else if constexpr (std::is_same_v<T, Pose>) {
          std::lock_guard lock(mutex_);
          replace(r, r.pose, lit("pose", {num(ev.x), num(ev.y), num(ev.heading)}));
        } else if constexpr (std::is_same_v<T, Obstacle>) {
          std::lock_guard lock(mutex_);
          replace(r, r.obstacle, lit("obstacle", {num(ev.distance_cm)}));
        } else if constexpr (std::is_same_v<T, Bump>) {
          std::lock_guard lock(mutex_);
          replace(r, r.bump, Term::atom("bump"));
        } else if constexpr (std::is_same_v<T, Battery>) {
          std::lock_guard lock(mutex_);
          replace(r, r.battery, lit("battery", {Term::number(ev.millivolts)}));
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
          replace(r, r.error, lit("nxt_error", {str(r.b.name), str(ev.text)}));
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
Term NxtEnvironment::Impl::body_down_percept(const Robot& r, const std::string& why) const {
  static const AtomId since = intern("since");
  double at = runtime_->clock().now_ms();
  if (r.body_down)
    for (const Term& annot : list_items(r.body_down->annots()))
      if (annot.functor() == since && annot.arity() == 1 && annot.arg(0).is_number()) at = annot.arg(0).number_value();
  return with_annots(lit("body_down", {str(r.b.name), str(why)}),
                     Term::list({Term::structure(since, {Term::number(std::floor(at))})}));
}

void NxtEnvironment::Impl::on_link(Robot& r, const LinkEvent& e) {
  if (stopping_) return;
  std::vector<ActionCallback> fail_waiters;
  bool give_up_exit = false, poke = false;
  {
    std::lock_guard lock(mutex_);
    switch (e.state) {
      case LinkState::connected:
        r.state = RobotState::connected;
        clear(r, r.disconnected);
        clear(r, r.body_down);
        r.failure_reported = false;
        r.connected_percept = true;
        add(r, lit("nxt_connected", {str(r.b.name)}));
        add(r, lit("body_up", {str(r.b.name)}));  // the neutral percepts (docs/teamwork.md)
        break;
      case LinkState::disconnected:
        r.state = RobotState::retrying;
        if (r.connected_percept) remove(r, lit("nxt_connected", {str(r.b.name)}));
        if (r.connected_percept) remove(r, lit("body_up", {str(r.b.name)}));
        r.connected_percept = false;
        r.failure_reported = true;
        replace(r, r.disconnected, lit("nxt_disconnected", {str(r.b.name), str(e.reason)}));
        replace(r, r.body_down, body_down_percept(r, e.reason));
        if (r.b.profile == ProfileKind::legacy) fail_waiters.swap(r.legacy_search_waiters);
        break;
      case LinkState::connect_failed:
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
          replace(r, r.disconnected, lit("nxt_disconnected", {str(r.b.name), str(e.reason)}));
          replace(r, r.body_down, body_down_percept(r, e.reason));
        }
        break;
      case LinkState::gave_up: {
        r.state = RobotState::gave_up;
        const std::string why = "gave up after " + std::to_string(r.b.retry) +
                                " connection attempts: " + e.reason;
        if (r.connected_percept) remove(r, lit("nxt_connected", {str(r.b.name)}));
        if (r.connected_percept) remove(r, lit("body_up", {str(r.b.name)}));
        r.connected_percept = false;
        replace(r, r.disconnected, lit("nxt_disconnected", {str(r.b.name), str(why)}));
        replace(r, r.body_down, body_down_percept(r, why));
        fail_waiters.swap(r.legacy_search_waiters);
        give_up_exit = r.b.exit_on_give_up;
        poke = true;
        std::fprintf(stderr, "teamd: agent %s: robot %s (%s) unreachable, %s%s\n", r.b.agent.c_str(),
                     r.b.name.c_str(), r.b.url.c_str(), why.c_str(),
                     give_up_exit ? "; stopping the MAS (nxt_give_up=\"exit\")"
                                  : "; its actions fail from now on (nxt_give_up=\"continue\")");
        break;
      }
    }
  }
  for (auto& w : fail_waiters) {
    w(ActionOutcome{false, "robot " + r.b.name + " disconnected: " + e.reason, Term()});
  }
  if (give_up_exit) {
    // A moment (200 ms real) for the agents to see their failed actions, then exit.
    const int code = o_.give_up_exit_code;
    Runtime* runtime = runtime_;
    runtime_->schedule_at(runtime_->clock().now_ms() + 200 * runtime_->clock().speed(),
                          [runtime, code] { runtime->stop(code); });
  } else if (poke) {
    // busy() may have become false: let the runtime look at idleness again.
    runtime_->schedule_at(runtime_->clock().now_ms(), [] {});
  }
}

}  // namespace teamd::nxt
