// The fake NXT's robot program: what the LeJOS rescuer and doctor programs do, on simulated
// time. The rescuer's waypoint search tour (which resumes after an obstacle: 2012 defect 1
// fixed), each sheet reported once per pass with a stable key; the doctor's drive, beep and
// attend with exactly one DONE per command id (defect 2 fixed); command ids remembered so a
// resent command never runs twice (a resent search, the PC's sign that it reconnected, gets
// this pass's FOUND reports again: a report lost with the link is not a patient lost);
// malformed input answered with ERR, never fatal.
// Speaks the teamd or the legacy profile. Not thread-safe: the fake NXT owns it.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "fake/world.h"
#include "protocol/messages.h"
#include "protocol/profile.h"

namespace teamd::nxt {

struct BrainOptions {
  RobotRole role = RobotRole::doctor;
  ProfileKind profile = ProfileKind::teamd;
  std::string name = "Doctor1";
  std::uint64_t seed = 1;
  std::optional<std::uint32_t> boot = std::nullopt;  // HELLO's boot number; default: from the seed
  double speed_cm_s = 18;                            // the 2012 robots' travel speed, about
  double turn_deg_s = 90;
  double beep_ms = 200;
  double legacy_attend_ms = 8000;  // the 2012 doctor's wait over a sheet
  double pose_period_ms = 1000;
  double battery_period_ms = 10000;
};

// The rescuer's tour, as the 2012 program hard-coded it.
const std::vector<RobotPose>& rescuer_tour();
// The 2012 start poses: Rescuer (20,20,0), Doctor1 (20,100,0), Doctor2 (20,200,0).
RobotPose start_pose_for(std::string_view name, RobotRole role);

class RobotBrain {
 public:
  RobotBrain(BrainOptions options, Arena arena, RobotPose start);

  // A connection opened / closed. teamd: HELLO goes first; legacy rescuer: the tour starts
  // with the first connection. While disconnected, transient reports (pose, obstacle, ...)
  // are dropped and reliable ones (DONE, FAIL, FOUND, end of search) wait.
  void connected();
  void disconnected();
  // One message (a writeUTF string) from the PC.
  void receive(std::string_view text);
  // Advances the simulation by `dt_ms` of mission time.
  void step(double dt_ms);
  std::vector<std::string> take_outbox();

  // The operator takes away the sheet reported with `key` (a discharged patient).
  bool remove_sheet(int key);

  // For tests and the SVG.
  const World& world() const { return world_; }
  int executions(CommandId id) const;
  const std::map<CommandId, int>& all_executions() const { return executions_; }
  const std::vector<int>& reported_keys() const { return reported_; }
  std::vector<int> removed_keys() const;
  std::size_t legacy_done_sent() const { return legacy_done_; }
  std::size_t beeps() const { return beeps_; }
  std::size_t reports_repeated() const { return reports_repeated_; }
  std::size_t halts() const { return halts_; }  // HALTs from a leaving PC
  bool searching() const;
  double sim_ms() const { return sim_ms_; }
  std::uint32_t boot() const { return boot_; }

 private:
  struct Job {
    std::int64_t id;  // < 0: internal (legacy targets have no id)
    Command command;
    bool legacy_visit = false;
  };
  enum class NavMode { off, drive, wait, turn, sidestep, back };
  enum class NavResult { running, arrived, gave_up };
  enum class Ledger { pending, done, failed };

  void send(std::string text, bool reliable);
  void send(const RobotMessage& m, bool reliable);
  void handle_teamd(std::string_view text);
  void handle_legacy(std::string_view text);
  void handle_command(CommandId id, const Command& c);
  void complete(std::int64_t id, bool ok, const std::string& reason);
  void fail_jobs(const std::string& reason, bool only_search);
  void start_job();
  void step_job(double dt);
  NavResult nav_step(double dt);
  void nav_to(double x, double y);
  void poll_colour(double dt);
  void report_found(std::size_t sheet);

  BrainOptions o_;
  World world_;
  std::mt19937_64 rng_;
  std::uint32_t boot_;
  double sim_ms_ = 0;
  bool connected_ = false;
  std::deque<std::pair<std::string, bool>> outbox_;

  std::string session_;  // the bridge's token: a new one resets the id memory
  std::map<CommandId, std::pair<Ledger, std::string>> ledger_;
  std::deque<CommandId> ledger_order_;
  std::map<CommandId, int> executions_;

  std::deque<Job> jobs_;
  std::optional<Job> current_;
  double job_timer_ = 0;
  int job_phase_ = 0;
  std::size_t waypoint_ = 0;
  std::int64_t next_internal_id_ = -1;
  bool legacy_tour_started_ = false;

  NavMode nav_ = NavMode::off;
  double tx_ = 0, ty_ = 0, nav_timer_ = 0, turn_left_ = 0, drive_left_ = 0;
  int detours_ = 0;

  std::map<std::size_t, int> keys_;  // sheet index -> key
  std::vector<bool> reported_this_pass_;
  std::map<std::size_t, Found> pass_reports_;  // sheet -> its FOUND in this pass
  std::size_t reports_repeated_ = 0, halts_ = 0;
  std::vector<int> reported_;
  int next_key_ = 1;
  double colour_timer_ = 0, pose_timer_ = 0, battery_timer_ = 0, track_timer_ = 0;
  std::size_t legacy_done_ = 0, beeps_ = 0;
};

}  // namespace teamd::nxt
