// Issue 14, defect 1: a doctor's robot that comes back only to say HELLO and one bad frame,
// then never again. The real teamd and fake-nxt processes; the returning "robot" is a raw
// socket in this test that writes HELLO and an unknown message in one segment (so the bridge
// reports connected and disconnected to the agent in one delivery), then closes and stops
// listening. The doctor must be declared lost again and the other doctor finish: before the
// fix the doctor's `+nxt_connected` plan abolished the fresh `nxt_disconnected` percept, the
// grace check then saw no disconnection, the doctor rejoined, was assigned a patient and the
// mission hung until --max-time.
#include "mission_run.h"
#include "raw_robots.h"

namespace teamd::mission_testing {
namespace {

TEST(VanishingRobot, ARobotBackOnlyForHelloAndABadFrameIsLostAgain) {
  TempDir dir("vanishing");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab)});
  ASSERT_TRUE(teamd->wait_for("] ASSIGNED injured 1 ", kMissionMs)) << teamd->out() << teamd->err();
  const std::string out = teamd->out();
  const auto at = out.find("] ASSIGNED injured 1 ");
  const std::string victim = out.substr(out.rfind('[', at) + 1, at - out.rfind('[', at) - 1);
  FakeRobot& robot = lab.robot_of(victim);
  const int port = std::stoi(robot.url().substr(robot.url().rfind(':') + 1));
  robot.kill();
  ASSERT_TRUE(teamd->wait_for("LOST " + victim, kMissionMs)) << teamd->out();
  OneShotRobot ghost(port, robot.name());
  ASSERT_TRUE(ghost.ok());
  Mission m = finish(*teamd);
  lab.stop();
  EXPECT_TRUE(ghost.served()) << m.err;
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  ASSERT_TRUE(m.summary()) << m.out;
  EXPECT_EQ(*m.summary(), (std::array<int, 3>{4, 4, 4})) << m.out;
  EXPECT_EQ(m.count("DISCHARGED injured"), 4) << m.out;
}

}  // namespace
}  // namespace teamd::mission_testing
