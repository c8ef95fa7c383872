// The fake robot program: command handling, jobs, navigation with obstacle detours, the
// colour poll.
#include "fake/robot_brain.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "protocol/legacy_profile.h"
#include "protocol/teamd_profile.h"

namespace teamd::nxt {
namespace {

constexpr double us_stop_cm = 25;  // the 2012 programs' ultrasonic threshold
constexpr double obstacle_wait_ms = 4000;
constexpr double sidestep_cm = 30;
constexpr int max_detours = 6;  // per target, then the waypoint is skipped
constexpr std::size_t ledger_capacity = 1024;
constexpr double colour_period_ms = 500;

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
std::string printable(std::string_view text) {
  std::string out;
  for (char c : text.substr(0, 200)) out += (c >= 0x20 && c <= 0x7E) ? c : '?';
  return out;
}

}  // namespace

const std::vector<RobotPose>& rescuer_tour() {
  static const std::vector<RobotPose> tour = {
      {170, 30, 0}, {170, 210, 0}, {50, 200, 0}, {160, 150, 0}, {170, 220, 0}};
  return tour;
}

RobotPose start_pose_for(std::string_view name, RobotRole role) {
  if (role == RobotRole::rescuer) return {20, 20, 0};
  if (name == "Doctor2" || name == "doctor2") return {20, 200, 0};
  return {20, 100, 0};
}

RobotBrain::RobotBrain(BrainOptions options, Arena arena, RobotPose start)
    : o_(std::move(options)),
      world_(std::move(arena), start, o_.seed),
      rng_(o_.seed * 7919 + 1),
      boot_(o_.boot.value_or(static_cast<std::uint32_t>(1 + o_.seed % 100000))),
      reported_this_pass_(world_.arena().sheets.size(), false) {}

// --- link -----------------------------------------------------------------------------------
void RobotBrain::connected() {
  connected_ = true;
  if (o_.profile == ProfileKind::teamd) {
    // HELLO before anything that waited for the link.
    outbox_.emplace_front(
        format_robot_message(Hello{o_.name, std::string(role_name(o_.role)), 1, boot_}), true);
  } else if (o_.role == RobotRole::rescuer && !legacy_tour_started_) {
    legacy_tour_started_ = true;  // the 2012 rescuer tours once its link is up
    jobs_.push_back({next_internal_id_--, Command::simple(CommandKind::start_search)});
    start_job();
  }
}

void RobotBrain::disconnected() {
  connected_ = false;
  std::deque<std::pair<std::string, bool>> kept;
  for (auto& m : outbox_) {
    if (m.second) kept.push_back(std::move(m));
  }
  outbox_ = std::move(kept);
}

void RobotBrain::send(std::string text, bool reliable) {
  if (!connected_ && !reliable) return;
  outbox_.emplace_back(std::move(text), reliable);
}

void RobotBrain::send(const RobotMessage& m, bool reliable) {
  if (o_.profile == ProfileKind::teamd) return send(format_robot_message(m), reliable);
  // Legacy robots say only three things.
  if (auto* f = std::get_if<Found>(&m)) return send(format_legacy_found(*f), true);
  if (std::holds_alternative<SearchEnd>(m)) return send(std::string(legacy_end), true);
  if (std::holds_alternative<LegacyDone>(m)) return send(std::string(legacy_done), true);
}

std::vector<std::string> RobotBrain::take_outbox() {
  std::vector<std::string> out;
  if (!connected_) return out;
  for (auto& m : outbox_) out.push_back(std::move(m.first));
  outbox_.clear();
  return out;
}

void RobotBrain::receive(std::string_view text) {
  if (o_.profile == ProfileKind::teamd) return handle_teamd(text);
  handle_legacy(text);
}

// --- commands -------------------------------------------------------------------------------
void RobotBrain::handle_teamd(std::string_view text) {
  auto parsed = parse_pc_message(text);
  if (!parsed) {
    // 2012 defect 6: a malformed message killed the receiver. Answer and keep going.
    return send(format_robot_message(RobotError{printable(parsed.error().message)}), false);
  }
  if (auto* h = std::get_if<PcHello>(&*parsed)) {
    if (h->session != session_) {
      session_ = h->session;
      ledger_.clear();
      ledger_order_.clear();
    }
  } else if (auto* p = std::get_if<Ping>(&*parsed)) {
    send(format_robot_message(Pong{p->n}), false);
  } else if (auto* c = std::get_if<PcCommand>(&*parsed)) {
    handle_command(c->id, c->command);
  } else if (std::holds_alternative<PcHalt>(*parsed)) {
    // The PC is leaving: motors off, the tour ended; the robot waits for the next link.
    ++halts_;
    fail_jobs("halted: the PC left", false);
  }
}

void RobotBrain::handle_legacy(std::string_view text) {
  if (o_.role != RobotRole::doctor) return;  // the 2012 rescuer reads nothing
  auto target = parse_legacy_target(text);
  if (!target) return;  // legacy robots have no way to say "bad message"; ignore it
  Job job{next_internal_id_--, Command::go_to(target->x, target->y, target->key, target->colour),
          true};
  jobs_.push_back(job);
  if (!current_) start_job();
}

void RobotBrain::handle_command(CommandId id, const Command& c) {
  if (auto it = ledger_.find(id); it != ledger_.end()) {
    // A resend after a reconnect: acknowledge again, report the outcome again, never redo.
    send(format_robot_message(Ack{id}), false);
    if (it->second.first == Ledger::pending && current_ &&
        current_->id == static_cast<std::int64_t>(id) && c.kind == CommandKind::start_search) {
      for (const auto& [sheet, found] : pass_reports_) {
        if (world_.removed(sheet)) continue;
        ++reports_repeated_;
        send(RobotMessage{found}, true);
      }
    }
    if (it->second.first == Ledger::done) send(format_robot_message(Done{id}), true);
    if (it->second.first == Ledger::failed)
      send(format_robot_message(Fail{id, it->second.second}), true);
    return;
  }
  ledger_[id] = {Ledger::pending, {}};
  ledger_order_.push_back(id);
  while (ledger_order_.size() > ledger_capacity) {
    ledger_.erase(ledger_order_.front());
    ledger_order_.pop_front();
  }
  send(format_robot_message(Ack{id}), false);
  switch (c.kind) {
    case CommandKind::stop:
      ++executions_[id];
      fail_jobs("stopped", false);
      return complete(id, true, "");
    case CommandKind::stop_search:
      ++executions_[id];
      fail_jobs("stopped by SEARCH_STOP", true);
      return complete(id, true, "");
    case CommandKind::remove_sheet:
      ++executions_[id];
      return remove_sheet(c.key)
                 ? complete(id, true, "")
                 : complete(id, false, "no sheet with key " + std::to_string(c.key));
    case CommandKind::start_search:
      if (o_.role != RobotRole::rescuer) {
        ++executions_[id];
        return complete(id, false, "not a rescuer");
      }
      break;
    default:
      break;
  }
  jobs_.push_back({id, c});
  if (!current_) start_job();
}

void RobotBrain::complete(std::int64_t id, bool ok, const std::string& reason) {
  if (id < 0) return;  // internal job
  const auto cid = static_cast<CommandId>(id);
  if (auto it = ledger_.find(cid); it != ledger_.end()) {
    it->second = {ok ? Ledger::done : Ledger::failed, reason};
  }
  if (ok) {
    send(format_robot_message(Done{cid}), true);
  } else {
    send(format_robot_message(Fail{cid, reason}), true);
  }
}

void RobotBrain::fail_jobs(const std::string& reason, bool only_search) {
  const auto matches = [&](const Job& j) {
    return !only_search || j.command.kind == CommandKind::start_search;
  };
  if (current_ && matches(*current_)) {
    complete(current_->id, false, reason);
    current_.reset();
    nav_ = NavMode::off;
  }
  std::deque<Job> kept;
  for (auto& j : jobs_) {
    if (matches(j)) {
      complete(j.id, false, reason);
    } else {
      kept.push_back(std::move(j));
    }
  }
  jobs_ = std::move(kept);
  if (!current_) start_job();
}

bool RobotBrain::remove_sheet(int key) {
  for (const auto& [sheet, k] : keys_) {
    if (k == key && !world_.removed(sheet)) {
      world_.remove_sheet(sheet);
      return true;
    }
  }
  return false;
}

std::vector<int> RobotBrain::removed_keys() const {
  std::vector<int> out;
  for (const auto& [sheet, key] : keys_) {
    if (world_.removed(sheet)) out.push_back(key);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int RobotBrain::executions(CommandId id) const {
  auto it = executions_.find(id);
  return it == executions_.end() ? 0 : it->second;
}

bool RobotBrain::searching() const {
  return current_ && current_->command.kind == CommandKind::start_search;
}

// --- jobs -----------------------------------------------------------------------------------
void RobotBrain::start_job() {
  if (current_ || jobs_.empty()) return;
  current_ = jobs_.front();
  jobs_.pop_front();
  if (current_->id >= 0) ++executions_[static_cast<CommandId>(current_->id)];
  job_phase_ = 0;
  job_timer_ = 0;
  const Command& c = current_->command;
  switch (c.kind) {
    case CommandKind::go_to:
      nav_to(c.x, c.y);
      break;
    case CommandKind::beep:
      ++beeps_;
      job_timer_ = o_.beep_ms;
      break;
    case CommandKind::attend:
      ++beeps_;
      job_timer_ = static_cast<double>(c.ms);
      break;
    case CommandKind::start_search:
      waypoint_ = 0;
      reported_this_pass_.assign(reported_this_pass_.size(), false);
      pass_reports_.clear();
      colour_timer_ = 0;  // polls from the tour's start: the same finds whenever it starts
      nav_to(rescuer_tour()[0].x, rescuer_tour()[0].y);
      break;
    default:
      break;
  }
}

void RobotBrain::step_job(double dt) {
  if (!current_) return;
  const Command& c = current_->command;
  bool finished = false, ok = true;
  std::string reason;
  switch (c.kind) {
    case CommandKind::beep:
    case CommandKind::attend:
      job_timer_ -= dt;
      finished = job_timer_ <= 0;
      break;
    case CommandKind::go_to:
      if (job_phase_ == 0) {
        const auto r = nav_step(dt);
        if (r == NavResult::gave_up) {
          finished = true;
          ok = false;
          reason = "unreachable";
        }
        if (r == NavResult::arrived) {
          send(RobotMessage{Pose{world_.odometry().x, world_.odometry().y,
                                 world_.odometry().heading}},
               false);
          if (!current_->legacy_visit) {
            finished = true;
            break;
          }
          job_phase_ = 1;  // the 2012 doctor: beep, wait 8 s over the sheet, then `done`
          ++beeps_;
          job_timer_ = o_.legacy_attend_ms;
        }
      } else {
        job_timer_ -= dt;
        if (job_timer_ <= 0) {
          ++legacy_done_;
          send(RobotMessage{LegacyDone{}}, true);
          current_.reset();
          return start_job();
        }
      }
      break;
    case CommandKind::start_search: {
      poll_colour(dt);
      const auto r = nav_step(dt);
      if (r != NavResult::running) {
        if (++waypoint_ >= rescuer_tour().size()) {
          send(RobotMessage{SearchEnd{}}, true);
          finished = true;
        } else {
          nav_to(rescuer_tour()[waypoint_].x, rescuer_tour()[waypoint_].y);
        }
      }
      break;
    }
    default:
      finished = true;
      break;
  }
  if (finished) {
    const auto id = current_->id;
    current_.reset();
    nav_ = NavMode::off;
    complete(id, ok, reason);
    start_job();
  }
}

void RobotBrain::step(double dt) {
  sim_ms_ += dt;
  step_job(dt);
  if ((track_timer_ += dt) >= 100) {
    track_timer_ = 0;
    world_.record_track();
  }
  if (o_.profile == ProfileKind::teamd && connected_) {
    if ((pose_timer_ += dt) >= o_.pose_period_ms) {
      pose_timer_ = 0;
      const auto& p = world_.odometry();
      send(RobotMessage{Pose{p.x, p.y, p.heading}}, false);
    }
    if ((battery_timer_ += dt) >= o_.battery_period_ms) {
      battery_timer_ = 0;
      send(RobotMessage{Battery{std::max(6000, 8200 - static_cast<int>(sim_ms_ / 2000))}}, false);
    }
  }
}

// --- navigation -----------------------------------------------------------------------------
void RobotBrain::nav_to(double x, double y) {
  tx_ = x;
  ty_ = y;
  nav_ = NavMode::drive;
  detours_ = 0;
}

RobotBrain::NavResult RobotBrain::nav_step(double dt) {
  const double travel = o_.speed_cm_s * dt / 1000, turn = o_.turn_deg_s * dt / 1000;
  const auto& p = world_.odometry();  // the robot steers by what it believes
  const double dist = std::hypot(tx_ - p.x, ty_ - p.y);
  switch (nav_) {
    case NavMode::off:
      return NavResult::arrived;
    case NavMode::drive: {
      if (dist < 1.0) {
        nav_ = NavMode::off;
        return NavResult::arrived;
      }
      const double err = normalize_degrees(deg(std::atan2(ty_ - p.y, tx_ - p.x)) - p.heading);
      if (std::abs(err) > 2) {
        world_.move(0, std::copysign(std::min(turn, std::abs(err)), err));
        return NavResult::running;
      }
      const double us = world_.ultrasonic();
      // An obstacle matters only if it is nearer than the target (a sheet by a wall is fine).
      if (us <= us_stop_cm && us + World::sensor_ahead < dist - 1) {
        send(RobotMessage{Obstacle{us}}, false);
        nav_ = NavMode::wait;
        nav_timer_ = obstacle_wait_ms;
        return NavResult::running;
      }
      if (!world_.move(std::min(travel, dist), 0)) {
        send(RobotMessage{Bump{}}, false);  // the touch sensor: back off, turn, resume
        nav_ = NavMode::back;
        drive_left_ = 10;
      }
      return NavResult::running;
    }
    case NavMode::wait:
      if ((nav_timer_ -= dt) > 0) return NavResult::running;
      if (world_.ultrasonic() > us_stop_cm) {
        nav_ = NavMode::drive;  // it moved away (another robot): carry on
        return NavResult::running;
      }
      if (++detours_ > max_detours) {
        nav_ = NavMode::off;
        return NavResult::gave_up;
      }
      {
        // Turn towards the freer side (the radar looks both ways), ties broken by the seed.
        const double left = world_.ultrasonic(90), right = world_.ultrasonic(-90);
        const bool go_left = left > right + 1 || (std::abs(left - right) <= 1 && (rng_() & 1));
        turn_left_ = go_left ? 90 : -90;
      }
      nav_ = NavMode::turn;
      drive_left_ = sidestep_cm;
      return NavResult::running;
    case NavMode::turn: {
      const double t = std::copysign(std::min(turn, std::abs(turn_left_)), turn_left_);
      world_.move(0, t);
      turn_left_ -= t;
      if (std::abs(turn_left_) < 1e-6) nav_ = NavMode::sidestep;
      return NavResult::running;
    }
    case NavMode::sidestep: {
      const double d = std::min(travel, drive_left_);
      if (world_.ultrasonic() < 12 || !world_.move(d, 0)) drive_left_ = 0;
      drive_left_ -= d;
      if (drive_left_ <= 0) nav_ = NavMode::drive;  // resume the way to the target (defect 1)
      return NavResult::running;
    }
    case NavMode::back: {
      const double d = std::min(travel, drive_left_);
      world_.move(-d, 0);
      drive_left_ -= d;
      if (drive_left_ <= 0) {
        // The 2012 turn after a bump: 90..135 degrees one way or 135..180 the other.
        std::uniform_real_distribution<double> mag(90, 135), mag2(135, 180);
        turn_left_ = (rng_() & 1) ? mag(rng_) : -mag2(rng_);
        nav_ = NavMode::turn;
        drive_left_ = 20;
        if (++detours_ > max_detours) {
          nav_ = NavMode::off;
          return NavResult::gave_up;
        }
      }
      return NavResult::running;
    }
  }
  return NavResult::running;
}

// --- colour ---------------------------------------------------------------------------------
void RobotBrain::poll_colour(double dt) {
  if ((colour_timer_ += dt) < colour_period_ms) return;
  colour_timer_ = 0;
  if (auto sheet = world_.sheet_under()) report_found(*sheet);
}

void RobotBrain::report_found(std::size_t sheet) {
  if (reported_this_pass_[sheet]) return;
  const std::string& colour = world_.arena().sheets[sheet].colour;
  // The 2012 rescuer reported only Red and Navy; teamd robots report every colour.
  if (o_.profile == ProfileKind::legacy && colour != "Red" && colour != "Navy") return;
  reported_this_pass_[sheet] = true;
  auto [it, fresh] = keys_.emplace(sheet, next_key_);
  if (fresh) ++next_key_;
  reported_.push_back(it->second);
  const auto& p = world_.odometry();
  const Found found{it->second, std::round(p.x), std::round(p.y), colour};
  pass_reports_[sheet] = found;
  send(RobotMessage{found}, true);
}

}  // namespace teamd::nxt
