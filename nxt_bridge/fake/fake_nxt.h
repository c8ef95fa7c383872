// FakeNxt: a simulated LeJOS NXT robot (rescuer or doctor) that speaks the wire exactly as a
// LeJOS program does: it listens (tcp:// or mem://), serves one connection at a time and
// then waits for the next, flushes through a 254-byte buffer, treats 00 00 as the end. Its
// world runs on the shared teamd::Clock, so --speed scales it with the bridge.
// Used by the `fake-nxt` program and in-process by `teamd --fake-nxt` and the tests.
//
// Thread safety: every public method may be called from any thread; the simulation runs on
// the io_context's threads (a strand). Keep the Clock alive as long as the FakeNxt.
#pragma once

#include <teamd/clock.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fake/arena_layout.h"
#include "fake/fault_plan.h"
#include "fake/world.h"
#include "protocol/messages.h"
#include "protocol/profile.h"
#include "wire/result.h"

namespace boost::asio {
class io_context;
}

namespace teamd::nxt {

struct FakeOptions {
  RobotRole role = RobotRole::doctor;
  std::string name = "Doctor1";
  ProfileKind profile = ProfileKind::teamd;
  Arena arena = default_arena();
  std::optional<RobotPose> start;  // default: the 2012 start pose for the name/role
  std::uint64_t seed = 1;
  std::optional<std::uint32_t> boot =
      std::nullopt;  // HELLO's boot number (a restarted program: a new one)
  FaultPlan faults;
  double step_ms = 20;  // simulation step (mission ms)
  double speed_cm_s = 18;
};

struct FakeSnapshot {
  RobotPose truth, odometry;
  double sim_ms = 0;
  std::size_t connections = 0, messages_sent = 0, messages_received = 0, beeps = 0,
              legacy_done_sent = 0;
  std::size_t links_dropped_by_faults = 0, frames_corrupted = 0, reports_repeated = 0, halts = 0;
  bool connected = false, searching = false;
  std::map<CommandId, int> executions;  // how often each command id was carried out
  std::vector<int> reported_keys;       // FOUND keys in report order (first reports of a pass)
  std::vector<int> removed_keys;        // sheets the operator took away
};

class FakeNxt {
 public:
  FakeNxt(boost::asio::io_context& io, const Clock& clock, FakeOptions options);
  ~FakeNxt();
  FakeNxt(const FakeNxt&) = delete;
  FakeNxt& operator=(const FakeNxt&) = delete;

  // Starts listening on tcp://IP:PORT (0 picks a port) or mem://NAME; returns the URL to
  // connect to. Call once.
  Result<std::string> listen(const std::string& url);
  // Closes the listener and the link (politely) and stops the simulation.
  void stop();
  // The operator removes a discharged patient's sheet (same as the teamd `REMOVE key`).
  bool remove_sheet(int key);

  FakeSnapshot snapshot() const;
  std::string svg() const;
  // A copy of the simulated world (arena, removed sheets, track), e.g. for a team picture.
  World world() const;
  const std::string& name() const;

  class Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace teamd::nxt
