// The fake NXT's physics: one differential-drive robot on an Arena. True pose versus the
// odometry the robot believes (a small seeded wheel bias makes them drift apart, as dead
// reckoning does), the colour sensor under the robot, the ultrasonic sensor (a +-20 degree
// cone, like the 2012 radar) and the touch sensor against walls and obstacles.
// Not thread-safe; the fake NXT owns it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fake/arena_layout.h"

namespace teamd::nxt {

// An angle in degrees brought into (-180, 180].
double normalize_degrees(double deg);

struct RobotPose {
  double x = 0, y = 0, heading = 0;  // cm, degrees (0 = +x, counter-clockwise)
};

class World {
 public:
  static constexpr double body_radius = 10.0;  // cm
  static constexpr double sensor_ahead = 8.0;  // ultrasonic sits 8 cm ahead of the centre
  static constexpr double max_range = 255.0;   // ultrasonic "nothing seen"

  World(Arena arena, RobotPose start, std::uint64_t seed);

  // Moves forward (negative: back) by `cm` and turns by `degrees`, as the wheels would.
  // Returns false (and does not move) if the body would hit a wall or obstacle: the bump.
  bool move(double cm, double degrees);

  const RobotPose& truth() const { return truth_; }
  const RobotPose& odometry() const { return odometry_; }

  // Index of the sheet under the colour sensor (not removed), if any.
  std::optional<std::size_t> sheet_under() const;
  // Distance from the ultrasonic sensor to the nearest wall/obstacle in the cone around
  // `heading_offset` degrees from the robot's heading.
  double ultrasonic(double heading_offset = 0) const;

  void remove_sheet(std::size_t index);
  bool removed(std::size_t index) const { return removed_.at(index); }
  const Arena& arena() const { return arena_; }
  const std::vector<RobotPose>& track() const { return track_; }
  void record_track();  // appends the true pose (called at a fixed sim interval)

 private:
  bool collides(double x, double y) const;
  double ray(double x, double y, double degrees) const;

  Arena arena_;
  RobotPose truth_, odometry_;
  double left_bias_, right_bias_;  // wheel scale errors
  std::vector<bool> removed_;
  std::vector<RobotPose> track_;
};

}  // namespace teamd::nxt
