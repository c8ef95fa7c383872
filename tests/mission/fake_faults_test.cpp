// What the soak relies on in the fake NXT, without links: the repeating faults parse (and bad
// ones are refused with the item named), and a resent search command gets this pass's FOUND
// reports again, except for sheets the operator removed.
#include <gtest/gtest.h>

#include <algorithm>

#include "fake/arena_layout.h"
#include "fake/fault_plan.h"
#include "fake/robot_brain.h"

namespace teamd::nxt {
namespace {

TEST(SoakFaults, RandomDropsAndCorruptionParse) {
  auto f = parse_fault_plan("drop_every_s=3,corrupt_prob=0.01,split=7");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_DOUBLE_EQ(f->drop_every_s, 3);
  EXPECT_DOUBLE_EQ(f->corrupt_prob, 0.01);
  EXPECT_EQ(f->split, 7u);
  EXPECT_TRUE(f->any());
  EXPECT_TRUE(parse_fault_plan("drop_every_s=0.5")->any());
}

TEST(SoakFaults, BadValuesAreRefusedWithTheItemNamed) {
  auto over = parse_fault_plan("corrupt_prob=1.5");
  ASSERT_FALSE(over);
  EXPECT_NE(over.error().message.find("corrupt_prob must be 0..1"), std::string::npos)
      << over.error().message;
  auto negative = parse_fault_plan("drop_every_s=-2");
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().message.find("'drop_every_s=-2'"), std::string::npos)
      << negative.error().message;
  EXPECT_FALSE(parse_fault_plan("drop_every_s=soon"));
}

std::vector<std::string> step_until(RobotBrain& brain, const std::string& prefix, int count) {
  std::vector<std::string> said;
  for (double t = 0; t < 600000; t += 20) {
    brain.step(20);
    for (auto& m : brain.take_outbox()) said.push_back(m);
    if (std::count_if(said.begin(), said.end(),
                      [&](const std::string& s) { return s.rfind(prefix, 0) == 0; }) >= count)
      break;
  }
  return said;
}

TEST(SoakFaults, AResentSearchGetsThisPassesReportsAgain) {
  RobotBrain brain(BrainOptions{RobotRole::rescuer, ProfileKind::teamd, "Rescuer", 1},
                   default_arena(), start_pose_for("Rescuer", RobotRole::rescuer));
  brain.connected();
  brain.receive("HELLO soak 1");
  brain.receive("CMD 1 SEARCH_START");
  const auto first = step_until(brain, "FOUND", 2);
  std::vector<std::string> founds;
  for (const auto& s : first)
    if (s.rfind("FOUND", 0) == 0) founds.push_back(s);
  ASSERT_EQ(founds.size(), 2u);
  ASSERT_TRUE(brain.remove_sheet(1));  // the operator took injured 1 away meanwhile

  // The link drops and comes back; the bridge says HELLO again and resends the pending search.
  brain.disconnected();
  brain.connected();
  brain.receive("HELLO soak 1");
  brain.receive("CMD 1 SEARCH_START");
  const auto again = brain.take_outbox();
  EXPECT_NE(std::find(again.begin(), again.end(), "ACK 1"), again.end());
  EXPECT_EQ(std::find(again.begin(), again.end(), founds[0]), again.end())
      << "a removed sheet is never reported";
  EXPECT_NE(std::find(again.begin(), again.end(), founds[1]), again.end())
      << "the same FOUND, same key and place";
  EXPECT_EQ(brain.reports_repeated(), 1u);
  EXPECT_EQ(brain.executions(1), 1) << "the search itself is not started again";
  // The tour goes on: every other sheet still comes, once, and the tour ends.
  const auto rest = step_until(brain, "SEARCH_END", 1);
  EXPECT_EQ(brain.reported_keys(), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_NE(std::find(rest.begin(), rest.end(), "DONE 1"), rest.end());
}

}  // namespace
}  // namespace teamd::nxt
