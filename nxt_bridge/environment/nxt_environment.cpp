// The environment adapter's life: .mas2j bindings -> RobotSessions (and FakeNxts with
// --fake-nxt) at start, busy while a robot link lives, polite closes, the SVG and the
// per-robot report at stop. Percepts: robot_percepts.cpp; actions: robot_actions.cpp.
#include <spdlog/spdlog.h>
#include <teamd/project.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "environment/environment_impl.h"
#include "fake/svg.h"

namespace teamd::nxt {

namespace asio = boost::asio;

// start(): the project's other environment, one Robot per binding (a session, and a fake
// NXT with --fake-nxt), then every session's callbacks and connection.
void NxtEnvironment::Impl::start(EnvironmentHost& runtime) {
  host_ = &runtime;
  started_ = true;
  make_other_environment();
  auto bindings = bindings_from_project(runtime.project());
  if (!bindings) {
    std::fprintf(stderr, "teamd: %s\n", bindings.error().message.c_str());
    return runtime.stop(2);
  }
  std::optional<Arena> arena;
  if (o_.fake_nxt && !o_.arena_path.empty()) {
    auto a = load_arena(o_.arena_path);
    if (!a) {
      std::fprintf(stderr, "teamd: --arena: %s\n", a.error().message.c_str());
      return runtime.stop(2);
    }
    arena = *a;
  }
  std::size_t index = 0;
  for (RobotBinding& b : *bindings) {
    auto r = std::make_unique<Robot>();
    r->role = binding_role(b);
    r->b = std::move(b);
    SessionOptions so = session_options(*r);
    if (o_.fake_nxt && !make_fake(*r, index, arena, so)) return runtime.stop(2);
    r->session = std::make_unique<RobotSession>(runtime.io_context(), runtime.clock(), so);
    by_agent_[r->b.agent] = r.get();
    robots_.push_back(std::move(r));
    ++index;
  }
  for (auto& r : robots_) connect(*r);
  if (other_) other_->start(runtime);
}

// The project's `environment:`, for the agents without a robot.
void NxtEnvironment::Impl::make_other_environment() {
  const MasProject& project = host_->project();
  if (project.environment.is_nil()) return;
  const std::string env(atom_name(project.environment.functor()));
  auto it = o_.other_environments.find(env);
  if (it != o_.other_environments.end()) {
    other_ = it->second(project.environment, *host_);
  } else {
    std::fprintf(stderr,
                 "teamd: no C++ environment named %s; agents without a robot act without one\n",
                 env.c_str());
  }
}

SessionOptions NxtEnvironment::Impl::session_options(const Robot& r) const {
  const double speed = host_->clock().speed();
  SessionOptions so;
  so.name = r.b.name;
  so.url = r.b.url;
  so.profile = r.b.profile;
  so.max_connect_attempts = r.b.retry;
  // Mission-ms timeouts with a floor in real time, so a fast --speed does not turn a
  // busy machine's scheduling hiccup into a dead link.
  so.connect_timeout_ms = std::max(5000.0, 2000.0 * speed);
  so.heartbeat_timeout_ms = std::max(4000.0, 1500.0 * speed);
  return so;
}

// --fake-nxt: the robot becomes an in-process FakeNxt on mem://NAME, the session's url.
bool NxtEnvironment::Impl::make_fake(Robot& r, std::size_t index, const std::optional<Arena>& arena,
                                     SessionOptions& so) {
  if (!r.role) {
    std::fprintf(stderr,
                 "teamd: agent %s: --fake-nxt cannot tell whether robot %s is a rescuer or a "
                 "doctor; add nxt_role=\"rescuer\" or nxt_role=\"doctor\"\n",
                 r.b.agent.c_str(), r.b.name.c_str());
    return false;
  }
  FakeOptions fo;
  fo.role = *r.role;
  fo.name = r.b.name;
  fo.profile = r.b.profile;
  if (arena) fo.arena = *arena;
  fo.seed = o_.seed + index;
  r.fake = std::make_unique<FakeNxt>(host_->io_context(), host_->clock(), fo);
  auto url = r.fake->listen("mem://" + r.b.name);
  if (!url) {
    std::fprintf(stderr, "teamd: fake NXT %s: %s\n", r.b.name.c_str(), url.error().message.c_str());
    return false;
  }
  spdlog::info("nxt {}: in-process fake {} ({} profile) on {} for agent {} (was {})", r.b.name,
               role_name(*r.role), profile_name(r.b.profile), *url, r.b.agent, r.b.url);
  so.url = *url;
  so.seed = o_.seed * 7919 + index + 1;
  return true;
}

// The session's events and link changes become percepts (robot_percepts.cpp); it connects.
void NxtEnvironment::Impl::connect(Robot& r) {
  std::weak_ptr<Impl> weak = weak_from_this();
  Robot* robot = &r;
  r.session->on_event([weak, robot](const std::string&, const RobotEvent& e) {
    if (auto self = weak.lock()) self->on_event(*robot, e);
  });
  r.session->on_link([weak, robot](const LinkEvent& e) {
    if (auto self = weak.lock()) self->on_link(*robot, e);
  });
  if (r.b.profile == ProfileKind::legacy) {
    spdlog::info(
        "nxt {}: legacy robot: no pose/obstacle/bump/battery percepts, no heartbeat, "
        "no command ids; beep, stop and stop_search do nothing",
        r.b.name);
  }
  r.session->start();
}

bool NxtEnvironment::Impl::busy() const {
  if (stopping_) return false;
  {
    std::lock_guard lock(mutex_);
    for (const auto& r : robots_) {
      if (r->state != RobotState::gave_up && r->state != RobotState::stopped) return true;
    }
  }
  return other_ && other_->busy();
}

void NxtEnvironment::Impl::stop() {
  if (!started_ || stopped_.exchange(true)) return;
  stopping_ = true;
  auto& io = host_->io_context();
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
  report();  // before the closes, which fail what is still outstanding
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
  final_frames_ = frame_totals();
  // Destroyed while the io_context still exists (their destructors post to it).
  for (auto& r : robots_) {
    r->session.reset();
    r->fake.reset();
  }
  if (other_) other_->stop();
}

// One line per robot at the end: how many commands the agent's actions sent and how they
// ended, and what the link went through (a soak run checks these against the robots' logs).
void NxtEnvironment::Impl::report() {
  std::lock_guard lock(mutex_);
  for (const auto& r : robots_) {
    const SessionStats s = r->session->stats();
    const std::size_t ended = r->commands_done + r->commands_failed;
    spdlog::info(
        "nxt {}: {} commands: {} done, {} failed, {} unfinished; {} connections, {} link losses, "
        "{} bad inputs, {} resends",
        r->b.name, r->commands, r->commands_done, r->commands_failed,
        r->commands > ended ? r->commands - ended : 0, s.connects, s.disconnects, s.bad_inputs,
        s.resends);
  }
}

std::pair<std::uint64_t, std::uint64_t> NxtEnvironment::Impl::frame_totals() const {
  std::pair<std::uint64_t, std::uint64_t> totals = final_frames_;
  for (const auto& r : robots_) {
    if (!r->session) continue;
    const SessionStats s = r->session->stats();
    totals.first += s.frames_received;
    totals.second += s.frames_sent;
  }
  return totals;
}

void NxtEnvironment::Impl::write_svg() {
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
  out << render_team_svg(
      worlds, host_->project().name + ": " + std::to_string(worlds.size()) + " fake NXTs");
  if (!out) std::fprintf(stderr, "teamd: cannot write %s\n", o_.svg_path.c_str());
}

NxtEnvironment::NxtEnvironment(NxtEnvironmentOptions options)
    : impl_(std::make_shared<Impl>(std::move(options))) {}
NxtEnvironment::~NxtEnvironment() { impl_->stop(); }
void NxtEnvironment::start(EnvironmentHost& host) { impl_->start(host); }
void NxtEnvironment::execute(const std::string& agent, const Term& action, ActionCallback done) {
  impl_->execute(agent, action, std::move(done));
}
void NxtEnvironment::stop() { impl_->stop(); }
bool NxtEnvironment::busy() const { return impl_->busy(); }

std::vector<std::pair<std::string, std::uint64_t>> NxtEnvironment::counters() const {
  const auto [received, sent] = impl_->frame_totals();
  return {{"robot frames received", received}, {"robot frames sent", sent}};
}

}  // namespace teamd::nxt
