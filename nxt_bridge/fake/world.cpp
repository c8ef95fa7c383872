// Kinematics and sensors of the fake NXT.
#include "fake/world.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace teamd::nxt {
namespace {

constexpr double track_width = 19.8;  // cm, the 2012 robots
double rad(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

double normalize_degrees(double deg) {
  while (deg > 180) deg -= 360;
  while (deg <= -180) deg += 360;
  return deg;
}

World::World(Arena arena, RobotPose start, std::uint64_t seed)
    : arena_(std::move(arena)),
      truth_(start),
      odometry_(start),
      removed_(arena_.sheets.size(), false) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> bias(0.0, 0.0005);
  left_bias_ = 1.0 + bias(rng);
  right_bias_ = 1.0 + bias(rng);
  track_.push_back(truth_);
}

bool World::move(double cm, double degrees) {
  // The commanded wheel travel; the true travel differs by each wheel's bias.
  const double turn_cm = rad(degrees) * track_width / 2;
  const double left = (cm - turn_cm) * left_bias_, right = (cm + turn_cm) * right_bias_;
  const double true_cm = (left + right) / 2;
  const double true_deg = (right - left) / track_width * 180.0 / std::numbers::pi;
  const double mid = rad(truth_.heading + true_deg / 2);
  const double nx = truth_.x + true_cm * std::cos(mid), ny = truth_.y + true_cm * std::sin(mid);
  if (cm != 0 && collides(nx, ny) && !collides(truth_.x, truth_.y)) return false;
  truth_ = {nx, ny, normalize_degrees(truth_.heading + true_deg)};
  const double omid = rad(odometry_.heading + degrees / 2);
  odometry_ = {odometry_.x + cm * std::cos(omid), odometry_.y + cm * std::sin(omid),
               normalize_degrees(odometry_.heading + degrees)};
  return true;
}

bool World::collides(double x, double y) const {
  const double r = body_radius;
  if (x - r < 0 || y - r < 0 || x + r > arena_.width || y + r > arena_.height) return true;
  for (const auto& b : arena_.obstacles) {
    const double cx = std::clamp(x, b.x0, b.x1), cy = std::clamp(y, b.y0, b.y1);
    if ((cx - x) * (cx - x) + (cy - y) * (cy - y) < r * r) return true;
  }
  return false;
}

double World::ray(double x, double y, double degrees) const {
  const double dx = std::cos(rad(degrees)), dy = std::sin(rad(degrees));
  double best = max_range;
  // Walls.
  if (dx > 1e-9) best = std::min(best, (arena_.width - x) / dx);
  if (dx < -1e-9) best = std::min(best, -x / dx);
  if (dy > 1e-9) best = std::min(best, (arena_.height - y) / dy);
  if (dy < -1e-9) best = std::min(best, -y / dy);
  // Boxes: slab intersection.
  for (const auto& b : arena_.obstacles) {
    double t0 = 0, t1 = max_range;
    bool hit = true;
    for (int axis = 0; axis < 2 && hit; ++axis) {
      const double o = axis ? y : x, d = axis ? dy : dx;
      const double lo = axis ? b.y0 : b.x0, hi = axis ? b.y1 : b.x1;
      if (std::abs(d) < 1e-9) {
        if (o < lo || o > hi) hit = false;
        continue;
      }
      double ta = (lo - o) / d, tb = (hi - o) / d;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) hit = false;
    }
    if (hit) best = std::min(best, t0);
  }
  return std::max(0.0, best);
}

double World::ultrasonic(double heading_offset) const {
  const double h = truth_.heading + heading_offset;
  const double sx = truth_.x + sensor_ahead * std::cos(rad(h));
  const double sy = truth_.y + sensor_ahead * std::sin(rad(h));
  double best = max_range;
  for (double off : {-20.0, -10.0, 0.0, 10.0, 20.0}) best = std::min(best, ray(sx, sy, h + off));
  return best;
}

std::optional<std::size_t> World::sheet_under() const {
  for (std::size_t i = 0; i < arena_.sheets.size(); ++i) {
    if (!removed_[i] && arena_.sheets[i].contains(truth_.x, truth_.y)) return i;
  }
  return std::nullopt;
}

void World::remove_sheet(std::size_t index) {
  if (index < removed_.size()) removed_[index] = true;
}

void World::record_track() {
  const auto& last = track_.back();
  if (std::abs(last.x - truth_.x) + std::abs(last.y - truth_.y) > 0.5) track_.push_back(truth_);
}

}  // namespace teamd::nxt
