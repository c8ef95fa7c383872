// The fake NXT's robot program without any link: the rescuer's tour (resuming after the
// rubble), sheets reported once with stable keys, the doctor's exactly-once DONE, ids
// remembered across resends, determinism.
#include <gtest/gtest.h>

#include "fake/arena_layout.h"
#include "fake/fault_plan.h"
#include "fake/robot_brain.h"
#include "protocol/teamd_profile.h"

namespace teamd::nxt {
namespace {

struct Said {
  std::vector<std::string> said;
  bool contains(const std::string& s) const {
    return std::find(said.begin(), said.end(), s) != said.end();
  }
  std::size_t count_prefix(const std::string& p) const {
    return static_cast<std::size_t>(
        std::count_if(said.begin(), said.end(), [&](auto& s) { return s.rfind(p, 0) == 0; }));
  }
};

// Steps `brain` until `until` holds for what it said, or `limit_ms` of sim time.
template <class Pred>
Said run_brain(RobotBrain& brain, Pred until, double limit_ms = 600000) {
  Said r;
  for (double t = 0; t < limit_ms; t += 20) {
    brain.step(20);
    for (auto& m : brain.take_outbox()) r.said.push_back(m);
    if (until(r)) break;
  }
  return r;
}

RobotBrain teamd_robot(RobotRole role, std::string name, std::uint64_t seed = 1) {
  RobotBrain brain(BrainOptions{role, ProfileKind::teamd, name, seed}, default_arena(),
                   start_pose_for(name, role));
  brain.connected();
  brain.receive("HELLO test 1");
  return brain;
}

TEST(FakeRobot, TheRescuerToursAroundTheRubbleAndReportsEverySheetOnce) {
  auto brain = teamd_robot(RobotRole::rescuer, "Rescuer");
  brain.receive("CMD 1 SEARCH_START");
  auto r = run_brain(brain, [](const Said& r) { return r.contains("SEARCH_END"); });
  ASSERT_TRUE(r.contains("SEARCH_END")) << "the tour must finish (2012 defect 1)";
  EXPECT_TRUE(r.contains("DONE 1"));
  EXPECT_TRUE(r.contains("HELLO Rescuer rescuer 1 2"));
  EXPECT_GE(r.count_prefix("OBSTACLE"), 1u) << "the default arena's rubble is in the way";
  EXPECT_EQ(r.count_prefix("FOUND"), 4u);
  EXPECT_EQ(brain.reported_keys(), (std::vector<int>{1, 2, 3, 4}));
  for (const auto& s : r.said) {
    if (s.rfind("FOUND", 0) == 0) {
      EXPECT_TRUE(parse_robot_message(s)) << s;
    }
  }
  // A second pass (from the tour's end, so it misses the first leg's sheet) reports the
  // sheets still there with their keys, and not the removed one.
  ASSERT_TRUE(brain.remove_sheet(2));
  EXPECT_FALSE(brain.remove_sheet(2));
  brain.receive("CMD 2 SEARCH_START");
  auto again = run_brain(brain, [](const Said& r) { return r.contains("DONE 2"); });
  EXPECT_EQ(brain.reported_keys(), (std::vector<int>{1, 2, 3, 4, 3, 4}));
  EXPECT_EQ(again.count_prefix("FOUND 2 "), 0u);
}

TEST(FakeRobot, TheTourIsDeterministicForASeed) {
  auto a = teamd_robot(RobotRole::rescuer, "Rescuer", 5),
       b = teamd_robot(RobotRole::rescuer, "Rescuer", 5);
  a.receive("CMD 1 SEARCH_START");
  b.receive("CMD 1 SEARCH_START");
  auto ra = run_brain(a, [](const Said& r) { return r.contains("SEARCH_END"); });
  auto rb = run_brain(b, [](const Said& r) { return r.contains("SEARCH_END"); });
  EXPECT_EQ(ra.said, rb.said);
}

TEST(FakeRobot, TheDoctorDrivesAttendsAndSaysDoneOncePerId) {
  auto brain = teamd_robot(RobotRole::doctor, "Doctor1");
  brain.receive("CMD 1 GOTO 100 26");
  brain.receive("CMD 2 ATTEND 8000");
  brain.receive("CMD 1 GOTO 100 26");  // a resend: acknowledged, never redone
  auto r = run_brain(brain, [](const Said& r) { return r.contains("DONE 2"); });
  ASSERT_TRUE(r.contains("DONE 2"));
  EXPECT_EQ(r.count_prefix("DONE 1"), 1u);
  EXPECT_EQ(brain.executions(1), 1);
  EXPECT_EQ(brain.executions(2), 1);
  EXPECT_NEAR(brain.world().truth().x, 100, 3);
  EXPECT_NEAR(brain.world().truth().y, 26, 3);
  brain.receive("CMD 1 GOTO 100 26");  // resent after completion: DONE again, no motion
  auto again = run_brain(
      brain, [](const Said& r) { return r.contains("DONE 1"); }, 1000);
  EXPECT_TRUE(again.contains("ACK 1"));
  EXPECT_TRUE(again.contains("DONE 1"));
  EXPECT_EQ(brain.executions(1), 1);
}

// Issue 14: teamd says HALT before it closes the link; the touring rescuer stops where it is
// (before, it went on touring and reporting sheets after teamd had exited).
TEST(FakeRobot, HaltStopsTheMotorsAndTheTour) {
  auto brain = teamd_robot(RobotRole::rescuer, "Rescuer");
  brain.receive("CMD 1 SEARCH_START");
  run_brain(
      brain, [](const Said&) { return false; }, 3000);  // touring
  brain.receive("HALT");
  auto r = run_brain(brain, [](const Said&) { return true; });
  EXPECT_TRUE(r.contains("FAIL 1 halted: the PC left")) << r.said.size();
  EXPECT_EQ(brain.halts(), 1u);
  const RobotPose at = brain.world().truth();
  run_brain(
      brain, [](const Said&) { return false; }, 5000);
  EXPECT_DOUBLE_EQ(brain.world().truth().x, at.x);
  EXPECT_DOUBLE_EQ(brain.world().truth().y, at.y);
}

TEST(FakeRobot, StopFailsQueuedMotionAndMalformedInputIsAnsweredWithErr) {
  auto brain = teamd_robot(RobotRole::doctor, "Doctor2");
  brain.receive("CMD 1 GOTO 170 30");
  brain.receive("CMD 2 BEEP");
  brain.receive("CMD 3 STOP");
  brain.receive("CMD 4 FLY");
  brain.receive("CMD 5 SEARCH_START");
  auto r = run_brain(brain, [](const Said&) { return true; });
  EXPECT_TRUE(r.contains("FAIL 1 stopped"));
  EXPECT_TRUE(r.contains("FAIL 2 stopped"));
  EXPECT_TRUE(r.contains("DONE 3"));
  EXPECT_TRUE(r.contains("FAIL 5 not a rescuer"));
  EXPECT_EQ(r.count_prefix("ERR "), 1u);
}

TEST(FakeRobot, ALegacyDoctorSaysDoneExactlyOncePerTarget) {
  RobotBrain brain(BrainOptions{RobotRole::doctor, ProfileKind::legacy, "Doctor1", 1},
                   default_arena(), start_pose_for("Doctor1", RobotRole::doctor));
  brain.connected();
  brain.receive("1;100;26;Red");
  brain.receive("2;60;100;Navy");
  brain.receive("garbage");  // ignored: legacy robots cannot complain
  auto r = run_brain(brain, [](const Said& r) { return r.said.size() >= 2; });
  EXPECT_EQ(r.said, (std::vector<std::string>{"done", "done"}));
  r = run_brain(
      brain, [](const Said&) { return false; }, 30000);
  EXPECT_TRUE(r.said.empty()) << "no extra done (2012 defect 2)";
}

TEST(FakeRobot, ALegacyRescuerToursOnConnectAndReportsRedAndNavyOnly) {
  RobotBrain brain(BrainOptions{RobotRole::rescuer, ProfileKind::legacy, "Rescuer", 1},
                   default_arena(), start_pose_for("Rescuer", RobotRole::rescuer));
  brain.connected();
  auto r = run_brain(brain, [](const Said& r) { return r.contains("end"); });
  ASSERT_TRUE(r.contains("end"));
  ASSERT_EQ(r.said.size(), 4u);
  EXPECT_EQ(r.said[0].substr(0, 2), "1;");
  EXPECT_TRUE(r.said[0].ends_with(";Red"));
}

TEST(Arena, TheTextFormatRoundTripsAndErrorsNameTheLine) {
  auto parsed = parse_arena(format_arena(default_arena()));
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->sheets.size(), 4u);
  EXPECT_EQ(parsed->obstacles.size(), 1u);
  auto custom = parse_arena("arena 240 200\nsheet 50 50 Light_gray # a comment\n");
  ASSERT_TRUE(custom);
  EXPECT_EQ(custom->sheets[0].colour, "Light gray");
  auto bad = parse_arena("arena 240 200\nsheet 1 2 Purple\n", "a.txt");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("a.txt:2"), std::string::npos);
  EXPECT_FALSE(parse_arena("sheet 1 2 Red\n"));
}

TEST(FaultPlan, ParsesEveryFault) {
  auto f = parse_fault_plan(
      "drop_after_msgs=5,drop_after_s=2.5,drop_prob=0.1,refuse_s=1,delay_ms=20,"
      "stall_after_msgs=3:500,split=3,corrupt_at=4,garbage_at=6,oversize_at=7,"
      "eos_at=8,unknown_at=9,truncate_at=10");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->drop_after_msgs, 5u);
  EXPECT_EQ(f->stall_ms, 500);
  EXPECT_EQ(f->truncate_at, 10u);
  EXPECT_TRUE(f->any());
  EXPECT_FALSE(parse_fault_plan("explode=1"));
  EXPECT_FALSE(parse_fault_plan("drop_prob=2"));
  EXPECT_FALSE(parse_fault_plan("split=x"));
}

}  // namespace
}  // namespace teamd::nxt
