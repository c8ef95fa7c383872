// Agent actions -> robot commands (docs/robots.md, "Actions"): argument checks, what a legacy
// robot does without, remove_sheet on the fakes' table, outcomes back to the intention.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "environment/environment_impl.h"
#include "mas/runtime.h"
#include "terms/term_print.h"

namespace teamd::nxt {

const std::vector<std::string>& NxtEnvironment::action_names() {
  static const std::vector<std::string> names = {
      "goto/2", "goto/4", "attend/1", "stop/0", "beep/0", "start_search/0", "stop_search/0",
      "remove_sheet/1"};
  return names;
}

void NxtEnvironment::Impl::execute(const std::string& agent, const Term& action, ActionCallback done) {
  auto it = by_agent_.find(agent);
  if (it == by_agent_.end()) {
    if (other_) return other_->execute(agent, action, std::move(done));
    return done(ActionOutcome{false, "no environment to execute " + to_string(action), Term()});
  }
  Robot& r = *it->second;
  const std::string f(atom_name(action.functor()));
  const std::size_t n = action.arity();
  auto fail = [&](const std::string& why) { done(ActionOutcome{false, why, Term()}); };
  auto number_arg = [&](std::size_t i) -> std::optional<double> {
    const Term& a = action.arg(i);
    if (!a.is_number()) return std::nullopt;
    return a.number_value();
  };
  if (stopping_) return fail("the MAS is stopping");
  {
    std::lock_guard lock(mutex_);
    if (r.state == RobotState::gave_up) {
      return fail("robot " + r.b.name + " is unreachable (given up: nxt_retry=" +
                  std::to_string(r.b.retry) + ")");
    }
  }
  const bool legacy = r.b.profile == ProfileKind::legacy;
  if (f == "goto" && (n == 2 || n == 4)) {
    auto x = number_arg(0), y = number_arg(1);
    if (!x || !y) return fail("goto(X, Y) needs numbers, got " + to_string(action));
    int key = 0;
    std::string colour;
    if (n == 4) {
      auto k = number_arg(2);
      const Term& c = action.arg(3);
      if (!k || !(c.is_atom() || c.is_string())) {
        return fail("goto(X, Y, Key, Colour) needs numbers and a colour atom, got " + to_string(action));
      }
      key = static_cast<int>(*k);
      colour = c.is_string() ? std::string(c.string_value())
                             : lejos_colour_name(std::string(atom_name(c.functor())));
    }
    return send(r, Command::go_to(*x, *y, key, colour), std::move(done));
  }
  if (f == "attend" && n == 1) {
    auto ms = number_arg(0);
    if (!ms || *ms < 0 || *ms > 86400000) return fail("attend(Ms) needs 0..86400000 ms, got " + to_string(action));
    if (legacy) {
      note(r, "attend", "attend(Ms) completes at once: a 2012 doctor attends 8 s by itself on "
                        "arrival, before its goto completes");
    }
    return send(r, Command::attend(static_cast<std::int64_t>(*ms)), std::move(done));
  }
  if (n == 0 && (f == "stop" || f == "beep" || f == "stop_search")) {
    const CommandKind kind = f == "stop" ? CommandKind::stop
                             : f == "beep" ? CommandKind::beep
                                           : CommandKind::stop_search;
    if (legacy) {
      note(r, f, f + " is not in the 2012 protocol: it succeeds and does nothing");
      return done(ActionOutcome{true, "", Term()});
    }
    return send(r, Command::simple(kind), std::move(done));
  }
  if (f == "start_search" && n == 0) {
    if (legacy) {
      note(r, "start_search",
           "start_search cannot be sent: a 2012 rescuer tours once connected; the action "
           "completes when it reports the end of its tour");
      std::unique_lock lock(mutex_);
      if (r.search_ended) {
        lock.unlock();
        return done(ActionOutcome{true, "", Term()});
      }
      r.legacy_search_waiters.push_back(std::move(done));
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (r.search_ended) remove(r, Term::atom("search_ended"));
      r.search_ended = false;
    }
    return send(r, Command::simple(CommandKind::start_search), std::move(done));
  }
  if (f == "remove_sheet" && n == 1) {
    auto k = number_arg(0);
    if (!k) return fail("remove_sheet(Key) needs a number, got " + to_string(action));
    const int key = static_cast<int>(*k);
    if (r.fake) {
      // The operator takes the paper off the one table: every fake rescuer forgets it.
      bool removed = false;
      for (auto& other : robots_) {
        if (other->fake && other->role == RobotRole::rescuer) removed |= other->fake->remove_sheet(key);
      }
      if (removed) return done(ActionOutcome{true, "", Term()});
      return fail("no sheet with key " + std::to_string(key) + " on the table");
    }
    if (legacy) {
      note(r, "remove_sheet", "remove_sheet(K) does nothing: the operator removes real sheets");
      return done(ActionOutcome{true, "", Term()});
    }
    return send(r, Command::remove_sheet(key), [done = std::move(done)](ActionOutcome o) mutable {
      // A real robot: "real sheets are removed by the operator" — nothing to do.
      if (!o.succeeded && o.reason.find("removed by the operator") != std::string::npos) {
        o = ActionOutcome{true, "", Term()};
      }
      done(std::move(o));
    });
  }
  std::string known;
  for (const auto& a : NxtEnvironment::action_names()) known += (known.empty() ? "" : ", ") + a;
  return fail("robot " + r.b.name + " has no action " + f + "/" + std::to_string(n) +
              " (robot actions: " + known + ")");
}

void NxtEnvironment::Impl::send(Robot& r, Command c, ActionCallback done) {
  const std::string name = r.b.name;
  {
    std::lock_guard lock(mutex_);
    ++r.commands;
  }
  Robot* robot = &r;
  std::weak_ptr<Impl> weak = weak_from_this();
  r.session->command(std::move(c), [done = std::move(done), name, robot, weak](const CommandOutcome& o) {
    if (auto self = weak.lock()) {
      std::lock_guard lock(self->mutex_);
      ++(o.ok ? robot->commands_done : robot->commands_failed);
    }
    if (o.ok) return done(ActionOutcome{true, "", Term()});
    done(ActionOutcome{false, "robot " + name + ": " + std::string(command_kind_name(o.command.kind)) +
                                  " failed: " + o.reason,
                       Term()});
  });
}

}  // namespace teamd::nxt
