// The environment adapter: .mas2j bindings -> RobotSessions (and FakeNxts with --fake-nxt),
// agent actions -> robot commands, robot events and link changes -> percepts.
// Session callbacks run on each session's strand; `mutex_` guards the per-robot state that
// execute() (agents' threads) shares with them.
#include "environment/nxt_environment.h"

#include <spdlog/spdlog.h>

#include <array>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>
#include <type_traits>
#include <variant>

#include "fake/fake_nxt.h"
#include "fake/svg.h"
#include "agent/agent.h"
#include "mas/runtime.h"
#include "protocol/text_fields.h"
#include "session/robot_session.h"
#include "terms/term_print.h"

namespace teamd::nxt {

namespace asio = boost::asio;

// --- bindings --------------------------------------------------------------------------------

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

// An option's text: strings as they are, atoms and numbers printed.
std::optional<std::string> option_text(const AgentDecl& decl, const std::string& key) {
  auto it = decl.options.find(key);
  if (it == decl.options.end()) return std::nullopt;
  const Term& v = it->second;
  if (v.is_string()) return std::string(v.string_value());
  if (v.is_number()) {
    const double n = v.number_value();
    if (n == std::floor(n) && std::fabs(n) < 1e15) return std::to_string(static_cast<long long>(n));
  }
  return to_string(v);
}

constexpr std::array<std::string_view, 13> lejos_colours = {
    "Red",   "Green", "Blue", "Yellow", "Navy",       "Orange",   "White",
    "Black", "Pink",  "Gray", "Light gray", "Dark Gray", "Cyan"};

}  // namespace

std::string colour_atom_name(const std::string& lejos_colour) {
  std::string out = lower(lejos_colour);
  for (char& c : out) {
    if (c == ' ' || c == '-') c = '_';
  }
  if (out.empty() || !(out[0] >= 'a' && out[0] <= 'z')) out = "colour_" + out;
  return out;
}

std::string lejos_colour_name(const std::string& atom_name) {
  for (auto name : lejos_colours) {
    if (colour_atom_name(std::string(name)) == atom_name) return std::string(name);
  }
  std::string out = atom_name;
  for (char& c : out) {
    if (c == '_') c = ' ';
  }
  if (!out.empty() && out[0] >= 'a' && out[0] <= 'z') out[0] = static_cast<char>(out[0] - 'a' + 'A');
  return out;
}

Result<std::vector<RobotBinding>> bindings_from_project(const MasProject& project) {
  std::vector<RobotBinding> out;
  std::set<std::string> names;
  for (const AgentDecl& decl : project.agents) {
    auto url = option_text(decl, "nxt");
    if (!url) {
      for (const auto& [key, value] : decl.options) {
        if (key.starts_with("nxt_")) {
          spdlog::warn("agent {}: option {} without nxt=\"...\" is ignored", decl.name, key);
        }
      }
      continue;
    }
    auto fail = [&](const std::string& why) {
      return make_error(ErrorKind::bad_address, "agent " + decl.name + ": " + why);
    };
    if (decl.numbered && decl.instances > 1) {
      return fail("#" + std::to_string(decl.instances) + " agents cannot share one robot (nxt=\"" +
                  *url + "\"); declare one agent per robot");
    }
    RobotBinding b;
    b.agent = decl.numbered ? decl.name + "1" : decl.name;
    b.url = *url;
    if (!(b.url.starts_with("bt://") || b.url.starts_with("tcp://") || b.url.starts_with("mem://"))) {
      return fail("nxt must be \"bt://ADDR[/CH]\", \"tcp://HOST:PORT\" or \"mem://NAME\", got \"" +
                  b.url + "\"");
    }
    b.name = option_text(decl, "nxt_name").value_or(b.agent);
    if (b.name.empty() || b.name.find_first_of(" \t\n") != std::string::npos) {
      return fail("nxt_name must be one word, got \"" + b.name + "\"");
    }
    if (!names.insert(b.name).second) return fail("robot name " + b.name + " is bound twice");
    if (auto p = option_text(decl, "nxt_profile")) {
      auto kind = parse_profile(*p);
      if (!kind) return fail("nxt_profile must be \"teamd\" or \"legacy\", got \"" + *p + "\"");
      b.profile = *kind;
    }
    if (auto r = option_text(decl, "nxt_role")) {
      auto role = parse_role(*r);
      if (!role) return fail("nxt_role must be \"rescuer\" or \"doctor\", got \"" + *r + "\"");
      b.role = *role;
    }
    if (auto r = option_text(decl, "nxt_retry")) {
      if (*r == "forever") {
        b.retry = 0;
      } else {
        auto n = parse_unsigned(*r, 1000000);
        if (!n || *n == 0) {
          return fail("nxt_retry must be \"forever\" or a number of attempts (1 or more), got \"" +
                      *r + "\"");
        }
        b.retry = static_cast<std::size_t>(*n);
      }
    }
    if (auto g = option_text(decl, "nxt_give_up")) {
      if (*g != "exit" && *g != "continue") {
        return fail("nxt_give_up must be \"exit\" or \"continue\", got \"" + *g + "\"");
      }
      b.exit_on_give_up = *g == "exit";
    }
    out.push_back(std::move(b));
  }
  return out;
}

std::optional<RobotRole> binding_role(const RobotBinding& b) {
  if (b.role) return b.role;
  for (const std::string& s : {lower(b.name), lower(b.agent)}) {
    if (s.find("rescuer") != std::string::npos) return RobotRole::rescuer;
    if (s.find("doctor") != std::string::npos) return RobotRole::doctor;
  }
  return std::nullopt;
}

const std::vector<std::string>& NxtEnvironment::action_names() {
  static const std::vector<std::string> names = {
      "goto/2", "goto/4", "attend/1", "stop/0", "beep/0", "start_search/0", "stop_search/0",
      "remove_sheet/1"};
  return names;
}

// --- the environment ------------------------------------------------------------------------

namespace {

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
  std::optional<Term> pose, obstacle, battery, bump, disconnected, error;
  // Percept changes not yet taken by the agent, in order (true: add), and where the pending
  // add of each replaced slot's value is: a newer value overwrites it there (see deliver()).
  std::vector<std::pair<bool, Term>> outbox;
  std::map<const std::optional<Term>*, std::size_t> pending_slot_add;
  bool delivery_posted = false;
  std::set<std::string> notes;  // "does without" notes, said once each
  std::vector<ActionCallback> legacy_search_waiters;
};

Term str(const std::string& s) { return Term::string(s); }
Term num(double v) { return Term::number(std::round(v * 10) / 10); }
Term lit(const char* f, std::vector<Term> args) { return Term::structure(intern(f), std::move(args)); }

}  // namespace

struct NxtEnvironment::Impl : std::enable_shared_from_this<Impl> {
  explicit Impl(NxtEnvironmentOptions o) : o_(std::move(o)) {}

  NxtEnvironmentOptions o_;
  Runtime* runtime_ = nullptr;
  std::unique_ptr<Environment> other_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::map<std::string, Robot*> by_agent_;
  mutable std::mutex mutex_;
  std::atomic<bool> stopping_{false}, stopped_{false}, started_{false};

  // ---- start ---------------------------------------------------------------------------------
  void start(Runtime& runtime) {
    runtime_ = &runtime;
    started_ = true;
    const MasProject& project = runtime.project();
    if (!project.environment.is_nil()) {
      const std::string env(atom_name(project.environment.functor()));
      auto it = o_.other_environments.find(env);
      if (it != o_.other_environments.end()) {
        other_ = it->second(project.environment, runtime);
      } else {
        std::fprintf(stderr,
                     "teamd: no C++ environment named %s; agents without a robot act without one\n",
                     env.c_str());
      }
    }
    auto bindings = bindings_from_project(project);
    if (!bindings) {
      std::fprintf(stderr, "teamd: %s\n", bindings.error().message.c_str());
      runtime.stop(2);
      return;
    }
    auto& io = *static_cast<asio::io_context*>(runtime.executor_context());
    const Clock& clock = runtime.clock();
    const double speed = clock.speed();
    std::optional<Arena> arena;
    if (o_.fake_nxt && !o_.arena_path.empty()) {
      auto a = load_arena(o_.arena_path);
      if (!a) {
        std::fprintf(stderr, "teamd: --arena: %s\n", a.error().message.c_str());
        runtime.stop(2);
        return;
      }
      arena = *a;
    }
    std::size_t index = 0;
    for (RobotBinding& b : *bindings) {
      auto r = std::make_unique<Robot>();
      r->role = binding_role(b);
      r->b = std::move(b);
      SessionOptions so;
      so.name = r->b.name;
      so.url = r->b.url;
      so.profile = r->b.profile;
      so.max_connect_attempts = r->b.retry;
      // Mission-ms timeouts with a floor in real time, so a fast --speed does not turn a
      // busy machine's scheduling hiccup into a dead link.
      so.connect_timeout_ms = std::max(5000.0, 2000.0 * speed);
      so.heartbeat_timeout_ms = std::max(4000.0, 1500.0 * speed);
      if (o_.fake_nxt) {
        if (!r->role) {
          std::fprintf(stderr,
                       "teamd: agent %s: --fake-nxt cannot tell whether robot %s is a rescuer or a "
                       "doctor; add nxt_role=\"rescuer\" or nxt_role=\"doctor\"\n",
                       r->b.agent.c_str(), r->b.name.c_str());
          runtime.stop(2);
          return;
        }
        FakeOptions fo;
        fo.role = *r->role;
        fo.name = r->b.name;
        fo.profile = r->b.profile;
        if (arena) fo.arena = *arena;
        fo.seed = o_.seed + index;
        r->fake = std::make_unique<FakeNxt>(io, clock, fo);
        auto url = r->fake->listen("mem://" + r->b.name);
        if (!url) {
          std::fprintf(stderr, "teamd: fake NXT %s: %s\n", r->b.name.c_str(), url.error().message.c_str());
          runtime.stop(2);
          return;
        }
        spdlog::info("nxt {}: in-process fake {} ({} profile) on {} for agent {} (was {})", r->b.name,
                     role_name(*r->role), profile_name(r->b.profile), *url, r->b.agent, r->b.url);
        so.url = *url;
        so.seed = o_.seed * 7919 + index + 1;
      }
      r->session = std::make_unique<RobotSession>(io, clock, so);
      by_agent_[r->b.agent] = r.get();
      robots_.push_back(std::move(r));
      ++index;
    }
    std::weak_ptr<Impl> weak = weak_from_this();
    for (auto& r : robots_) {
      Robot* robot = r.get();
      robot->session->on_event([weak, robot](const std::string&, const RobotEvent& e) {
        if (auto self = weak.lock()) self->on_event(*robot, e);
      });
      robot->session->on_link([weak, robot](const LinkEvent& e) {
        if (auto self = weak.lock()) self->on_link(*robot, e);
      });
      if (robot->b.profile == ProfileKind::legacy) {
        spdlog::info("nxt {}: legacy robot: no pose/obstacle/bump/battery percepts, no heartbeat, "
                     "no command ids; beep, stop and stop_search do nothing",
                     robot->b.name);
      }
      robot->session->start();
    }
    if (other_) other_->start(runtime);
  }

  // ---- percepts ------------------------------------------------------------------------------
  // Percept changes go to the robot's outbox (under mutex_) and reach the agent in order, in
  // one task at a time, taken only while the agent's event queue is short. A value replacing
  // one the agent has not taken yet (a pose after a pose) overwrites it in the outbox. So a
  // robot flooding its link costs a bounded outbox and one task per agent cycle, and its
  // agent sees the latest reports at its own pace, as Jason perceives the current state
  // each cycle; the agent's turns stay short and no other agent waits behind them.
  static constexpr std::size_t max_agent_events_for_percepts = 1000;

  void add(Robot& r, const Term& t) { queue_percept(r, true, t); }
  void remove(Robot& r, const Term& t) { queue_percept(r, false, t); }
  void replace(Robot& r, std::optional<Term>& slot, const Term& t) {
    auto pending = r.pending_slot_add.find(&slot);
    if (pending != r.pending_slot_add.end()) {
      r.outbox[pending->second].second = t;  // the agent never saw the previous value
      slot = t;
      return;
    }
    if (slot) remove(r, *slot);
    slot = t;
    add(r, t);
    r.pending_slot_add[&slot] = r.outbox.size() - 1;
  }
  void clear(Robot& r, std::optional<Term>& slot) {
    if (!slot) return;
    remove(r, *slot);
    slot.reset();
    r.pending_slot_add.erase(&slot);
  }
  void queue_percept(Robot& r, bool add, const Term& t) {
    if (stopping_) return;
    r.outbox.emplace_back(add, t);
    if (r.delivery_posted) return;
    r.delivery_posted = true;
    post_delivery(r);
  }
  void post_delivery(Robot& r) {
    runtime_->post_to_agent(r.b.agent, [weak = weak_from_this(), robot = &r](Agent& a) {
      if (auto self = weak.lock()) self->deliver(*robot, a);
    });
  }
  // On the agent's thread.
  void deliver(Robot& r, Agent& a) {
    if (a.events().size() > max_agent_events_for_percepts) {
      a.post_task([weak = weak_from_this(), robot = &r](Agent& again) {  // next cycle
        if (auto self = weak.lock()) self->deliver(*robot, again);
      });
      return;
    }
    std::vector<std::pair<bool, Term>> changes;
    {
      std::lock_guard lock(mutex_);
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
  void note(Robot& r, const std::string& key, const std::string& text) {
    std::lock_guard lock(mutex_);
    if (!r.notes.insert(key).second) return;
    std::fprintf(stderr, "teamd: nxt %s (legacy robot): %s\n", r.b.name.c_str(), text.c_str());
  }

  void on_event(Robot& r, const RobotEvent& e) {
    if (stopping_) return;
    std::visit(
        [&](const auto& ev) {
          using T = std::decay_t<decltype(ev)>;
          if constexpr (std::is_same_v<T, Hello>) {
            spdlog::info("nxt {}: hello from {} ({}, protocol {}, boot {})", r.b.name, ev.name, ev.role,
                         ev.version, ev.boot);
            auto role = parse_role(ev.role);
            if (r.role && role && *role != *r.role) {
              spdlog::warn("nxt {}: bound as a {} but the robot says it is a {}", r.b.name,
                           role_name(*r.role), ev.role);
            }
          } else if constexpr (std::is_same_v<T, Found>) {
            std::lock_guard lock(mutex_);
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

  void on_link(Robot& r, const LinkEvent& e) {
    if (stopping_) return;
    std::vector<ActionCallback> fail_waiters;
    bool give_up_exit = false, poke = false;
    {
      std::lock_guard lock(mutex_);
      switch (e.state) {
        case LinkState::connected:
          r.state = RobotState::connected;
          clear(r, r.disconnected);
          r.failure_reported = false;
          r.connected_percept = true;
          add(r, lit("nxt_connected", {str(r.b.name)}));
          break;
        case LinkState::disconnected:
          r.state = RobotState::retrying;
          if (r.connected_percept) remove(r, lit("nxt_connected", {str(r.b.name)}));
          r.connected_percept = false;
          r.failure_reported = true;
          replace(r, r.disconnected, lit("nxt_disconnected", {str(r.b.name), str(e.reason)}));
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
          }
          break;
        case LinkState::gave_up: {
          r.state = RobotState::gave_up;
          const std::string why = "gave up after " + std::to_string(r.b.retry) +
                                  " connection attempts: " + e.reason;
          if (r.connected_percept) remove(r, lit("nxt_connected", {str(r.b.name)}));
          r.connected_percept = false;
          replace(r, r.disconnected, lit("nxt_disconnected", {str(r.b.name), str(why)}));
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

  // ---- actions -------------------------------------------------------------------------------
  void execute(const std::string& agent, const Term& action, ActionCallback done) {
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

  void send(Robot& r, Command c, ActionCallback done) {
    const std::string name = r.b.name;
    r.session->command(std::move(c), [done = std::move(done), name](const CommandOutcome& o) {
      if (o.ok) return done(ActionOutcome{true, "", Term()});
      done(ActionOutcome{false, "robot " + name + ": " + std::string(command_kind_name(o.command.kind)) +
                                    " failed: " + o.reason,
                         Term()});
    });
  }

  // ---- busy / stop ---------------------------------------------------------------------------
  bool busy() const {
    if (stopping_) return false;
    {
      std::lock_guard lock(mutex_);
      for (const auto& r : robots_) {
        if (r->state != RobotState::gave_up && r->state != RobotState::stopped) return true;
      }
    }
    return other_ && other_->busy();
  }

  void stop() {
    if (!started_ || stopped_.exchange(true)) return;
    stopping_ = true;
    auto& io = *static_cast<asio::io_context*>(runtime_->executor_context());
    const bool run_here = io.stopped();
    auto closed = std::make_shared<std::atomic<std::size_t>>(0);
    std::size_t expected = 0;
    std::vector<ActionCallback> waiters;
    {
      std::lock_guard lock(mutex_);
      for (auto& r : robots_) {
        r->state = RobotState::stopped;
        for (auto& w : r->legacy_search_waiters) waiters.push_back(std::move(w));
        r->legacy_search_waiters.clear();
      }
    }
    for (auto& w : waiters) w(ActionOutcome{false, "the MAS is stopping", Term()});
    for (auto& r : robots_) {
      ++expected;
      r->session->stop([closed] { closed->fetch_add(1); });  // polite close: flush, 00 00, linger
    }
    // The runtime's threads have left the io_context by now (it calls stop() after run());
    // run it here until every link is closed, within the budget.
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(o_.close_budget_ms));
    if (run_here) {
      io.restart();
      while (closed->load() < expected && std::chrono::steady_clock::now() < deadline) {
        if (io.run_one_for(std::chrono::milliseconds(20)) == 0 && io.stopped()) break;
      }
    } else {
      while (closed->load() < expected && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    if (closed->load() < expected) {
      spdlog::warn("nxt: {} of {} robot links did not close within {} ms", expected - closed->load(),
                   expected, o_.close_budget_ms);
    }
    write_svg();
    for (auto& r : robots_) {
      if (r->fake) r->fake->stop();
    }
    if (run_here) {
      if (io.stopped()) io.restart();
      io.run_for(std::chrono::milliseconds(20));  // let the fakes' closes leave
      io.stop();
    }
    // Destroyed while the io_context still exists (their destructors post to it).
    for (auto& r : robots_) {
      r->session.reset();
      r->fake.reset();
    }
    if (other_) other_->stop();
  }

  void write_svg() {
    if (o_.svg_path.empty()) return;
    std::vector<std::pair<std::string, World>> worlds;
    for (auto& r : robots_) {
      if (r->fake) worlds.emplace_back(r->b.name, r->fake->world());
    }
    if (worlds.empty()) {
      std::fprintf(stderr, "teamd: --svg: no in-process fake NXT to draw (use --fake-nxt)\n");
      return;
    }
    std::ofstream out(o_.svg_path);
    out << render_team_svg(worlds, runtime_->project().name + ": " + std::to_string(worlds.size()) +
                                       " fake NXTs");
    if (!out) std::fprintf(stderr, "teamd: cannot write %s\n", o_.svg_path.c_str());
  }
};

NxtEnvironment::NxtEnvironment(NxtEnvironmentOptions options)
    : impl_(std::make_shared<Impl>(std::move(options))) {}
NxtEnvironment::~NxtEnvironment() { impl_->stop(); }
void NxtEnvironment::start(Runtime& runtime) { impl_->start(runtime); }
void NxtEnvironment::execute(const std::string& agent, const Term& action, ActionCallback done) {
  impl_->execute(agent, action, std::move(done));
}
void NxtEnvironment::stop() { impl_->stop(); }
bool NxtEnvironment::busy() const { return impl_->busy(); }

}  // namespace teamd::nxt
