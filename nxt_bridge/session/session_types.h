// The values a RobotSession hands to its user (the agent runtime's environment adapter):
// options, command outcomes, robot events, link state changes. Plain values.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <variant>

#include "link/robot_link.h"
#include "protocol/messages.h"
#include "protocol/profile.h"

namespace teamd::nxt {

struct SessionOptions {
  std::string name;  // robot name in logs and callbacks, e.g. "Rescuer"
  std::string url;   // bt://..., tcp://..., mem://...
  ProfileKind profile = ProfileKind::teamd;
  // All times are mission milliseconds (teamd::Clock): they scale with --speed.
  double connect_timeout_ms = 5000;
  double backoff_initial_ms = 250;  // first retry; doubles per failure
  double backoff_max_ms = 8000;
  double backoff_jitter = 0.25;           // +-25 % so robots do not retry in lockstep
  double heartbeat_interval_ms = 1000;    // teamd: PING period
  double heartbeat_timeout_ms = 4000;     // teamd: nothing heard for this long = dead link
  double close_linger_ms = 200;           // polite close: wait after sending 00 00
  std::size_t max_in_flight_bytes = 200;  // unacknowledged command bytes (robot buffer: 256)
  std::size_t max_connect_attempts = 0;   // consecutive failures before giving up; 0 = never
  std::uint64_t seed = 0;                 // jitter and the session token; 0 = from the clock
  // Makes the link for each attempt; default: make_link(url). Tests wrap it with faults.
  std::function<Result<std::unique_ptr<RobotLink>>()> link_factory;
};

struct CommandOutcome {
  CommandId id = 0;
  Command command;
  bool ok = false;
  std::string reason;  // why it failed ("stopped", "robot restarted", "session stopped", ...)
};
using OutcomeHandler = std::function<void(const CommandOutcome&)>;

// What the robot reports that the agent should perceive.
using RobotEvent = std::variant<Hello, Found, Pose, Obstacle, Bump, Battery, SearchEnd, RobotError>;
using EventHandler = std::function<void(const std::string& robot, const RobotEvent&)>;

enum class LinkState : std::uint8_t {
  connected,       // ready for commands (teamd: after HELLO)
  disconnected,    // an established link went down; the session reconnects
  connect_failed,  // one attempt failed (reason says why); the session retries
  gave_up,         // max_connect_attempts reached; outstanding commands failed
};
const char* link_state_name(LinkState state);

struct LinkEvent {
  LinkState state = LinkState::connected;
  std::string robot;
  std::string reason;
};
using LinkHandler = std::function<void(const LinkEvent&)>;

}  // namespace teamd::nxt
