// RobotSession: the bridge's connection manager for one robot, on a caller-provided
// io_context (its own strand). Connects with a timeout, reconnects with exponential backoff
// and jitter, detects dead links (teamd heartbeat, or socket errors), keeps commands across
// reconnects so none is lost and none done twice, and reports robot events and link state.
// It knows nothing of the agent runtime: an environment adapter maps command() to agent
// actions, events to percepts and link events to nxt_connected/nxt_disconnected.
//
// Thread safety: every public method may be called from any thread. All callbacks run on
// the session's strand, one at a time, never inside the call that caused them. One session's
// failures never touch another's. Keep the Clock alive for the session's lifetime; destroy a
// session only after stop()'s callback ran or once the io_context no longer runs.
#pragma once

#include <teamd/clock.h>

#include <functional>
#include <memory>

#include "session/session_types.h"

namespace boost::asio {
class io_context;
}

namespace teamd::nxt {

struct SessionStats {
  std::size_t connects = 0, disconnects = 0, failed_attempts = 0, bad_inputs = 0;
  std::size_t commands_sent = 0, resends = 0, outstanding = 0;
  std::size_t frames_received = 0, frames_sent = 0;  // LeJOS packets, whole messages
  std::size_t commands_acked = 0;                    // ACKs received (teamd profile)
  double heartbeat_rtt_ms = -1;  // the last PING's round trip, mission ms; -1: none yet
  bool connected = false;
};

class RobotSession {
 public:
  RobotSession(boost::asio::io_context& io, const Clock& clock, SessionOptions options);
  ~RobotSession();
  RobotSession(const RobotSession&) = delete;
  RobotSession& operator=(const RobotSession&) = delete;

  // Set callbacks before start().
  void on_event(EventHandler handler);
  void on_link(LinkHandler handler);

  void start();

  // Queues a command; `done` runs exactly once with its outcome (done, failed, or the session
  // stopped). Returns the command's id. Commands wait while the robot is disconnected.
  CommandId command(Command command, OutcomeHandler done);

  // Polite close (flush, 00 00, linger); outstanding commands fail with "session stopped".
  void stop(std::function<void()> done = {});

  const std::string& name() const;
  SessionStats stats() const;

  class Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace teamd::nxt
