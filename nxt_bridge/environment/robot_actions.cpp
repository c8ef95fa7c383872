// Agent actions -> robot commands (docs/robots.md, "Actions"): one table of actions per
// robot profile (teamd, the 2012 legacy protocol, the in-process fake's table), each row
// an action's name, arity and what it does; outcomes go back to the intention.
#include <spdlog/spdlog.h>
#include <teamd/project.h>
#include <teamd/term.h>

#include <array>
#include <cstdio>
#include <span>
#include <string_view>

#include "environment/environment_impl.h"

namespace teamd::nxt {
namespace {

using EnvImpl = NxtEnvironment::Impl;

struct RobotAction {
  std::string_view name;
  std::size_t arity;
  void (*run)(EnvImpl& env, Robot& r, const Term& action, ActionCallback done);
};
using RobotActions = std::span<const RobotAction>;

void fail_action(ActionCallback& done, const std::string& why) {
  done(ActionOutcome{false, why, Term()});
}
void succeed_action(ActionCallback& done) { done(ActionOutcome{true, "", Term()}); }

std::optional<double> robot_number_arg(const Term& action, std::size_t i) {
  const Term& a = action.arg(i);
  if (!a.is_number()) return std::nullopt;
  return a.number_value();
}

// ---- what every profile does alike ----

void act_go_to(EnvImpl& env, Robot& r, const Term& action, ActionCallback done) {
  auto x = robot_number_arg(action, 0), y = robot_number_arg(action, 1);
  if (!x || !y) return fail_action(done, "goto(X, Y) needs numbers, got " + to_string(action));
  int key = 0;
  std::string colour;
  if (action.arity() == 4) {
    auto k = robot_number_arg(action, 2);
    const Term& c = action.arg(3);
    if (!k || !(c.is_atom() || c.is_string())) {
      return fail_action(done, "goto(X, Y, Key, Colour) needs numbers and a colour atom, got " +
                                   to_string(action));
    }
    key = static_cast<int>(*k);
    colour = c.is_string() ? std::string(c.string_value())
                           : lejos_colour_name(std::string(atom_name(c.functor())));
  }
  env.send(r, Command::go_to(*x, *y, key, colour), std::move(done));
}

std::optional<std::int64_t> attend_ms(const Term& action, ActionCallback& done) {
  auto ms = robot_number_arg(action, 0);
  if (!ms || *ms < 0 || *ms > 86400000) {
    fail_action(done, "attend(Ms) needs 0..86400000 ms, got " + to_string(action));
    return std::nullopt;
  }
  return static_cast<std::int64_t>(*ms);
}

std::optional<int> sheet_key(const Term& action, ActionCallback& done) {
  auto k = robot_number_arg(action, 0);
  if (!k) {
    fail_action(done, "remove_sheet(Key) needs a number, got " + to_string(action));
    return std::nullopt;
  }
  return static_cast<int>(*k);
}

// ---- the teamd profile ----

void act_attend(EnvImpl& env, Robot& r, const Term& action, ActionCallback done) {
  if (auto ms = attend_ms(action, done)) env.send(r, Command::attend(*ms), std::move(done));
}

template <CommandKind kind>
void act_simple(EnvImpl& env, Robot& r, const Term&, ActionCallback done) {
  env.send(r, Command::simple(kind), std::move(done));
}

void act_start_search(EnvImpl& env, Robot& r, const Term&, ActionCallback done) {
  {
    std::lock_guard lock(env.mutex_);
    if (r.search_ended) env.remove(r, Term::atom("search_ended"));
    r.search_ended = false;
  }
  env.send(r, Command::simple(CommandKind::start_search), std::move(done));
}

void act_remove_sheet(EnvImpl& env, Robot& r, const Term& action, ActionCallback done) {
  auto key = sheet_key(action, done);
  if (!key) return;
  env.send(r, Command::remove_sheet(*key), [done = std::move(done)](ActionOutcome o) mutable {
    // A real robot: "real sheets are removed by the operator": nothing to do.
    if (!o.succeeded && o.reason.find("removed by the operator") != std::string::npos) {
      o = ActionOutcome{true, "", Term()};
    }
    done(std::move(o));
  });
}

// ---- the 2012 legacy profile: what its robots do without ----

void act_legacy_attend(EnvImpl& env, Robot& r, const Term& action, ActionCallback done) {
  auto ms = attend_ms(action, done);
  if (!ms) return;
  env.note(r, "attend",
           "attend(Ms) completes at once: a 2012 doctor attends 8 s by itself on "
           "arrival, before its goto completes");
  env.send(r, Command::attend(*ms), std::move(done));
}

void act_legacy_nothing(EnvImpl& env, Robot& r, const Term& action, ActionCallback done) {
  const std::string f(atom_name(action.functor()));
  env.note(r, f, f + " is not in the 2012 protocol: it succeeds and does nothing");
  succeed_action(done);
}

void act_legacy_start_search(EnvImpl& env, Robot& r, const Term&, ActionCallback done) {
  env.note(r, "start_search",
           "start_search cannot be sent: a 2012 rescuer tours once connected; the action "
           "completes when it reports the end of its tour");
  std::unique_lock lock(env.mutex_);
  if (r.search_ended) {
    lock.unlock();
    return succeed_action(done);
  }
  r.legacy_search_waiters.push_back(std::move(done));
}

void act_legacy_remove_sheet(EnvImpl& env, Robot& r, const Term& action, ActionCallback done) {
  if (!sheet_key(action, done)) return;
  env.note(r, "remove_sheet", "remove_sheet(K) does nothing: the operator removes real sheets");
  succeed_action(done);
}

// ---- in-process fakes (either profile): the operator's one table ----

void act_fake_remove_sheet(EnvImpl& env, Robot&, const Term& action, ActionCallback done) {
  auto key = sheet_key(action, done);
  if (!key) return;
  // The operator takes the paper off the one table: every fake rescuer forgets it.
  bool removed = false;
  for (auto& other : env.robots_) {
    if (other->fake && other->role == RobotRole::rescuer)
      removed |= other->fake->remove_sheet(*key);
  }
  if (removed) return succeed_action(done);
  fail_action(done, "no sheet with key " + std::to_string(*key) + " on the table");
}

constexpr std::array teamd_actions{
    RobotAction{"goto", 2, act_go_to},
    RobotAction{"goto", 4, act_go_to},
    RobotAction{"attend", 1, act_attend},
    RobotAction{"stop", 0, act_simple<CommandKind::stop>},
    RobotAction{"beep", 0, act_simple<CommandKind::beep>},
    RobotAction{"start_search", 0, act_start_search},
    RobotAction{"stop_search", 0, act_simple<CommandKind::stop_search>},
    RobotAction{"remove_sheet", 1, act_remove_sheet}};
constexpr std::array legacy_actions{RobotAction{"goto", 2, act_go_to},
                                    RobotAction{"goto", 4, act_go_to},
                                    RobotAction{"attend", 1, act_legacy_attend},
                                    RobotAction{"stop", 0, act_legacy_nothing},
                                    RobotAction{"beep", 0, act_legacy_nothing},
                                    RobotAction{"start_search", 0, act_legacy_start_search},
                                    RobotAction{"stop_search", 0, act_legacy_nothing},
                                    RobotAction{"remove_sheet", 1, act_legacy_remove_sheet}};

constexpr auto with_fake_table(std::array<RobotAction, 8> actions) {
  for (RobotAction& a : actions)
    if (a.name == "remove_sheet") a.run = act_fake_remove_sheet;
  return actions;
}
constexpr auto fake_teamd_actions = with_fake_table(teamd_actions);
constexpr auto fake_legacy_actions = with_fake_table(legacy_actions);

RobotActions actions_for(const Robot& r) {
  const bool legacy = r.b.profile == ProfileKind::legacy;
  if (r.fake) return legacy ? RobotActions(fake_legacy_actions) : RobotActions(fake_teamd_actions);
  return legacy ? RobotActions(legacy_actions) : RobotActions(teamd_actions);
}

}  // namespace

const std::vector<std::string>& NxtEnvironment::action_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const RobotAction& a : teamd_actions)
      out.push_back(std::string(a.name) + "/" + std::to_string(a.arity));
    return out;
  }();
  return names;
}

void NxtEnvironment::Impl::execute(const std::string& agent, const Term& action,
                                   ActionCallback done) {
  auto it = by_agent_.find(agent);
  if (it == by_agent_.end()) {
    if (other_) return other_->execute(agent, action, std::move(done));
    return fail_action(done, "no environment to execute " + to_string(action));
  }
  Robot& r = *it->second;
  if (stopping_) return fail_action(done, "the MAS is stopping");
  {
    std::lock_guard lock(mutex_);
    if (r.state == RobotState::gave_up) {
      return fail_action(done, "robot " + r.b.name + " is unreachable (given up: nxt_retry=" +
                                   std::to_string(r.b.retry) + ")");
    }
  }
  const std::string_view f = atom_name(action.functor());
  for (const RobotAction& a : actions_for(r)) {
    if (a.name == f && a.arity == action.arity()) return a.run(*this, r, action, std::move(done));
  }
  std::string known;
  for (const auto& a : NxtEnvironment::action_names()) known += (known.empty() ? "" : ", ") + a;
  fail_action(done, "robot " + r.b.name + " has no action " + std::string(f) + "/" +
                        std::to_string(action.arity()) + " (robot actions: " + known + ")");
}

void NxtEnvironment::Impl::send(Robot& r, Command c, ActionCallback done) {
  const std::string name = r.b.name;
  {
    std::lock_guard lock(mutex_);
    ++r.commands;
  }
  Robot* robot = &r;
  std::weak_ptr<Impl> weak = weak_from_this();
  r.session->command(
      std::move(c), [done = std::move(done), name, robot, weak](const CommandOutcome& o) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          ++(o.ok ? robot->commands_done : robot->commands_failed);
        }
        if (o.ok) return done(ActionOutcome{true, "", Term()});
        done(ActionOutcome{false,
                           "robot " + name + ": " + std::string(command_kind_name(o.command.kind)) +
                               " failed: " + o.reason,
                           Term()});
      });
}

}  // namespace teamd::nxt
