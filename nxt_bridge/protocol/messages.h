// What travels between the bridge and a robot, independent of the wire profile: commands
// (with ids in the teamd profile), robot events, heartbeats. Plain values; thread-safe to copy.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace teamd::nxt {

using CommandId = std::uint32_t;

enum class CommandKind : std::uint8_t {
  go_to,  // drive to (x, y) cm
  stop,   // stop now; queued motion commands fail with "stopped"
  beep,
  attend,        // stay and attend for `ms` mission milliseconds
  start_search,  // rescuer: run the search tour
  stop_search,
  remove_sheet,  // operator: sheet `key` was taken away (discharged patient); fake NXT only
};
std::string_view command_kind_name(CommandKind kind);

struct Command {
  CommandKind kind = CommandKind::beep;
  double x = 0, y = 0;  // go_to
  std::int64_t ms = 0;  // attend
  int key = 0;          // remove_sheet; go_to: the patient number a legacy doctor is sent
  std::string colour;   // go_to: the colour field of a legacy doctor target (default "Red")

  static Command go_to(double x, double y, int key = 0, std::string colour = {}) {
    Command c{CommandKind::go_to, x, y, 0, key, std::move(colour)};
    return c;
  }
  static Command simple(CommandKind kind) { return Command{kind, 0, 0, 0, 0, {}}; }
  static Command attend(std::int64_t ms) { return Command{CommandKind::attend, 0, 0, ms, 0, {}}; }
  static Command remove_sheet(int key) {
    return Command{CommandKind::remove_sheet, 0, 0, 0, key, {}};
  }
  bool operator==(const Command&) const = default;
};

// Heartbeat, both directions.
struct Ping {
  std::uint32_t n = 0;
  bool operator==(const Ping&) const = default;
};
struct Pong {
  std::uint32_t n = 0;
  bool operator==(const Pong&) const = default;
};

// PC -> robot.
struct PcHello {
  std::string session;  // the bridge's session token: a new token resets the robot's id memory
  int version = 1;
  bool operator==(const PcHello&) const = default;
};
struct PcCommand {
  CommandId id = 0;
  Command command;
  bool operator==(const PcCommand&) const = default;
};
// The PC is leaving (teamd stops): stop the motors and the search now, whatever runs.
struct PcHalt {
  bool operator==(const PcHalt&) const = default;
};
using PcMessage = std::variant<PcHello, PcCommand, Ping, Pong, PcHalt>;

// Robot -> PC.
struct Hello {
  std::string name, role;
  int version = 1;
  std::uint32_t boot = 0;  // changes when the robot program restarts (its id memory is gone)
  bool operator==(const Hello&) const = default;
};
struct Ack {
  CommandId id = 0;
  bool operator==(const Ack&) const = default;
};
struct Done {
  CommandId id = 0;
  bool operator==(const Done&) const = default;
};
struct Fail {
  CommandId id = 0;
  std::string reason;
  bool operator==(const Fail&) const = default;
};
struct Found {
  int key = 0;  // injured person number, from 1, stable for a sheet
  double x = 0, y = 0;
  std::string colour;  // LeJOS colour name: Red, Navy, Green, ...
  bool operator==(const Found&) const = default;
};
struct Pose {
  double x = 0, y = 0, heading = 0;
  bool operator==(const Pose&) const = default;
};
struct Obstacle {
  double distance_cm = 0;
  bool operator==(const Obstacle&) const = default;
};
struct Bump {
  bool operator==(const Bump&) const = default;
};
struct Battery {
  int millivolts = 0;
  bool operator==(const Battery&) const = default;
};
struct SearchEnd {
  bool operator==(const SearchEnd&) const = default;
};
struct RobotError {
  std::string text;
  bool operator==(const RobotError&) const = default;
};
struct LegacyDone {
  bool operator==(const LegacyDone&) const = default;
};  // `done`, no id

using RobotMessage = std::variant<Hello, Ack, Done, Fail, Found, Pose, Obstacle, Bump, Battery,
                                  SearchEnd, Ping, Pong, RobotError, LegacyDone>;

// Severity from colour, as the 2012 agents computed it: Red 3, Navy 2, Green 1, else 0.
int colour_severity(std::string_view colour);

}  // namespace teamd::nxt
