// What the NXT bridge knows of each robot, as plain values for the web inspector: the link,
// its counters and heartbeat, the poses and sheets the robot reported, and (fake NXTs in
// this process) the simulated world as a second layer.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace teamd::nxt {

struct RobotPoint {
  double x = 0, y = 0, heading = 0;  // cm, degrees
};

struct RobotSheet {
  int key = 0;  // reported sheets: the robot's key; the fake world's: index from 1
  double x = 0, y = 0, w = 0, h = 0;
  std::string colour;
  bool removed = false;  // the fake world's: the operator took it away
};

struct FakeWorldStatus {
  double width = 0, height = 0;
  RobotPoint truth;               // where the fake robot really is
  std::vector<RobotPoint> track;  // its true track (thinned to at most 2000 points)
  std::vector<RobotSheet> sheets;
  struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  std::vector<Box> obstacles;
};

struct RobotStatus {
  std::string agent, name, url, profile, role;
  std::string link;  // connecting, connected, retrying, gave_up, stopped
  std::size_t commands = 0, commands_done = 0, commands_failed = 0;  // the agent's actions
  std::size_t sent = 0, acked = 0, resent = 0, outstanding = 0;      // on the wire
  std::size_t connects = 0, disconnects = 0;
  double heartbeat_rtt_ms = -1;         // -1: none measured yet
  std::optional<RobotPoint> pose;       // the last pose the robot reported
  std::vector<RobotPoint> track;        // the poses it reported
  std::vector<RobotSheet> found;        // the sheets it reported
  std::optional<FakeWorldStatus> fake;  // an in-process fake NXT
};

}  // namespace teamd::nxt
