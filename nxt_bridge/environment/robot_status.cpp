// NxtEnvironment::status(): the robots as the inspector shows them (robot_status.h).
#include "environment/environment_impl.h"

namespace teamd::nxt {

namespace {

const char* robot_state_text(RobotState s) {
  switch (s) {
    case RobotState::connecting:
      return "connecting";
    case RobotState::connected:
      return "connected";
    case RobotState::retrying:
      return "retrying";
    case RobotState::gave_up:
      return "gave_up";
    case RobotState::stopped:
      return "stopped";
  }
  return "unknown";
}

template <class Point>
std::vector<RobotPoint> thinned_track(const std::vector<Point>& points, std::size_t max_points) {
  const std::size_t every = points.size() / max_points + 1;
  std::vector<RobotPoint> out;
  for (std::size_t i = 0; i < points.size(); i += every)
    out.push_back({points[i].x, points[i].y, points[i].heading});
  return out;
}

FakeWorldStatus fake_world_status(const FakeNxt& fake) {
  FakeWorldStatus status;
  const World world = fake.world();
  const Arena& arena = world.arena();
  status.width = arena.width;
  status.height = arena.height;
  const RobotPose truth = fake.snapshot().truth;
  status.truth = {truth.x, truth.y, truth.heading};
  status.track = thinned_track(world.track(), robot_track_points);
  for (std::size_t i = 0; i < arena.sheets.size(); ++i) {
    const Sheet& s = arena.sheets[i];
    status.sheets.push_back(
        {static_cast<int>(i + 1), s.x, s.y, s.w, s.h, s.colour, world.removed(i)});
  }
  for (const Box& b : arena.obstacles) status.obstacles.push_back({b.x0, b.y0, b.x1, b.y1});
  return status;
}

}  // namespace

void NxtEnvironment::Impl::record_pose(Robot& r, const Pose& pose) {
  r.pose = pose;
  if (r.track.size() >= robot_track_points) {  // keep every other point: the whole mission, coarser
    std::size_t kept = 0;
    for (std::size_t i = 0; i < r.track.size(); i += 2) r.track[kept++] = r.track[i];
    r.track.resize(kept);
  }
  r.track.push_back(pose);
}

std::vector<RobotStatus> NxtEnvironment::status() const {
  std::vector<RobotStatus> out;
  for (const auto& robot : impl_->robots_) {
    const Robot& r = *robot;
    RobotStatus s;
    s.agent = r.b.agent;
    s.name = r.b.name;
    s.url = r.b.url;
    s.profile = std::string(profile_name(r.b.profile));
    if (r.role) s.role = std::string(role_name(*r.role));
    {
      std::lock_guard lock(impl_->mutex_);
      s.link = robot_state_text(r.state);
      s.commands = r.commands;
      s.commands_done = r.commands_done;
      s.commands_failed = r.commands_failed;
      if (r.pose) s.pose = RobotPoint{r.pose->x, r.pose->y, r.pose->heading};
      s.track = thinned_track(r.track, robot_track_points);
      for (const Found& f : r.found) s.found.push_back({f.key, f.x, f.y, 0, 0, f.colour, false});
    }
    if (r.session) {
      const SessionStats stats = r.session->stats();
      s.sent = stats.commands_sent;
      s.acked = stats.commands_acked;
      s.resent = stats.resends;
      s.outstanding = stats.outstanding;
      s.connects = stats.connects;
      s.disconnects = stats.disconnects;
      s.heartbeat_rtt_ms = stats.heartbeat_rtt_ms;
    }
    if (r.fake) s.fake = fake_world_status(*r.fake);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace teamd::nxt
