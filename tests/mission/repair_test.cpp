// Repair end to end with processes: the real teamd and three fake-nxt processes, one of them
// killed (SIGKILL) mid-mission. A doctor's robot gone for good: the other doctor finishes the
// work. Gone and back: the doctor rejoins. The rescuer's robot gone: the task is impossible,
// the team is told, teamd exits by itself with status 3.
#include "mission_run.h"

namespace teamd::mission_testing {
namespace {

// The doctor assigned the first patient (the one to kill while it drives there).
std::string first_assigned_doctor(ChildProcess& teamd) {
  if (!teamd.wait_for("] ASSIGNED injured 1 ", kMissionMs)) return "";
  const std::string out = teamd.out();
  const auto at = out.find("] ASSIGNED injured 1 ");
  const auto open = out.rfind('[', at);
  return out.substr(open + 1, at - open - 1);
}

std::string other_doctor(const std::string& d) { return d == "doctor1" ? "doctor2" : "doctor1"; }

TEST(RepairOverTcp, ADoctorsRobotKilledForGoodTheOtherDoctorFinishes) {
  TempDir dir("doctor-killed");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab)});
  const std::string victim = first_assigned_doctor(*teamd);
  ASSERT_FALSE(victim.empty()) << teamd->out() << teamd->err();
  lab.robot_of(victim).kill();
  Mission m = finish(*teamd);
  lab.stop();
  const std::string survivor = other_doctor(victim);
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  const int lost = m.line("LOST " + victim);
  ASSERT_GE(lost, 0) << m.out;
  EXPECT_GT(m.line("[rescuer] team for plan p: [[rescuer,[r1]],[" + survivor + ",[r2]]]", lost),
            lost)
      << m.out;
  EXPECT_EQ(*m.summary(), (std::array<int, 3>{4, 4, 4})) << m.out;
  // After the loss the survivor does all the work (the victim was killed on its way to its
  // first patient, so normally it attended nobody).
  for (const auto& [k, doctor] : m.attended_by()) {
    if (doctor == victim) {
      EXPECT_LT(m.line("ATTENDED injured " + std::to_string(k) + " by " + victim), lost) << m.out;
    } else {
      EXPECT_EQ(doctor, survivor) << "injured " << k << "\n" << m.out;
    }
  }
  EXPECT_LT(m.line("[" + victim + "] ASSIGNED", lost), 0) << "the victim works again\n" << m.out;
  EXPECT_EQ(m.count("DISCHARGED injured"), 4) << m.out;
}

TEST(RepairOverTcp, ADoctorsRobotKilledAndRestartedRejoins) {
  TempDir dir("doctor-restarted");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab)});
  const std::string victim = first_assigned_doctor(*teamd);
  ASSERT_FALSE(victim.empty()) << teamd->out() << teamd->err();
  lab.robot_of(victim).kill();
  ASSERT_TRUE(teamd->wait_for("LOST " + victim, kMissionMs)) << teamd->out();
  ASSERT_TRUE(lab.robot_of(victim).start());  // the same port: the bridge reconnects by itself
  Mission m = finish(*teamd);
  lab.stop();
  const std::string survivor = other_doctor(victim);
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  const int lost = m.line("LOST " + victim);
  const int alone =
      m.line("[rescuer] team for plan p: [[rescuer,[r1]],[" + survivor + ",[r2]]]", lost);
  ASSERT_GT(alone, lost) << m.out;
  // Back in the team (at the end of the list: it rejoined), and it works again.
  const int rejoined = m.line(
      "[rescuer] team for plan p: [[rescuer,[r1]],[" + survivor + ",[r2]],[" + victim + ",[r2]]]",
      alone);
  ASSERT_GT(rejoined, alone) << m.out;
  EXPECT_GT(m.line("[" + victim + "] ASSIGNED injured", rejoined), rejoined) << m.out;
  EXPECT_EQ(*m.summary(), (std::array<int, 3>{4, 4, 4})) << m.out;
  EXPECT_TRUE(m.has("[" + victim + "] told by the team: mission achieved")) << m.out;
}

TEST(RepairOverTcp, TheRescuersRobotKilledTheTaskIsImpossible) {
  TempDir dir("rescuer-killed");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab)});
  ASSERT_TRUE(teamd->wait_for("FOUND injured 1 ", kMissionMs)) << teamd->out() << teamd->err();
  lab.rescuer.kill();
  Mission m = finish(*teamd);
  lab.stop();
  EXPECT_EQ(m.status, 3) << m.out << m.err;  // .stopMAS(0, 3): the mission is impossible
  EXPECT_TRUE(m.has("LOST rescuer")) << m.out;
  EXPECT_TRUE(m.has("[rescuer] MISSION IMPOSSIBLE: uncovered([r1])")) << m.out;
  EXPECT_TRUE(m.has("[rescuer] task rescue ended: impossible")) << m.out;
  EXPECT_TRUE(m.has("[doctor1] told by the team: mission impossible")) << m.out;
  EXPECT_TRUE(m.has("[doctor2] told by the team: mission impossible")) << m.out;
  EXPECT_TRUE(m.has("RESCUE SUMMARY: ")) << m.out;  // what was done before, for the operator
  EXPECT_EQ(m.err.find("Aborted"), std::string::npos) << m.err;
}

}  // namespace
}  // namespace teamd::mission_testing
