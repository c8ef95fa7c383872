// End to end: the real teamd binary runs the projects of tests/teamwork/projects/ (pure
// AgentSpeak, no robots) and the minesweepers example; stdout and exit status checked.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "sanitizer_pace.h"

namespace {

struct Outcome {
  int status = -1;
  std::string out;
  std::vector<std::string> lines;

  bool has(const std::string& text) const { return out.find(text) != std::string::npos; }
  // Index of the first line containing `text`, -1 when none.
  int line(const std::string& text) const {
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].find(text) != std::string::npos) return static_cast<int>(i);
    return -1;
  }
  int count(const std::string& text) const {
    int n = 0;
    for (const auto& l : lines)
      if (l.find(text) != std::string::npos) ++n;
    return n;
  }
};

// Mission time 10x real time (less under a sanitizer); --threads 1 for determinism; a hard
// limit of 30 s of mission time.
Outcome teamd(const std::string& project, double speed = 10) {
  const std::string cmd = std::string(TEAMD_BINARY) + " --threads 1 --speed " +
                          teamd::testing::paced_speed_arg(speed) + " --max-time 30 " +
                          std::string(TEAMD_SOURCE_DIR) + "/" + project + " 2>&1";
  Outcome run;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::istringstream in(run.out);
  for (std::string l; std::getline(in, l);) run.lines.push_back(l);
  return run;
}

Outcome rescue(const std::string& name) {
  return teamd("tests/teamwork/projects/rescue/" + name + ".mas2j");
}

// ---------------------------------------------------------------- recognition

TEST(Recognition, NothingMissingPerformsAlone) {
  Outcome r = rescue("alone");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(
      r.has("[medic] teamwork: recognition: rescue with plan p requires [r1,r2], missing []"))
      << r.out;
  EXPECT_TRUE(r.has("[medic] teamwork: performing rescue alone with plan p")) << r.out;
  EXPECT_FALSE(r.has("call for proposals")) << r.out;
  EXPECT_FALSE(r.has("[doctor1]")) << r.out;
  EXPECT_TRUE(r.has(
      "[medic] mission accomplished: [(injured(1)-medic),(injured(2)-medic),(injured(3)-medic)]"))
      << r.out;
}

// ---------------------------------------------------------------- formation

TEST(Formation, NoVolunteerBeforeTheDeadlineFailsTheGoal) {
  Outcome r = rescue("formation_nobody");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("[rescuer] no team: missing [r2]")) << r.out;
  EXPECT_FALSE(r.has("[bystander] teamwork: volunteering")) << r.out;
  // The late proposal arrives after the deadline and is dropped.
  EXPECT_LT(r.line("[rescuer] no team"), r.line("[slowpoke] proposing late")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] proposals kept after the deadline: 0")) << r.out;
}

TEST(Formation, TwoVolunteersForOneRequirementOneIsChosenDeterministically) {
  for (int i = 0; i < 2; ++i) {
    Outcome r = rescue("formation_two");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(r.has("[doctor1] teamwork: volunteering")) << r.out;
    EXPECT_TRUE(r.has("[doctor2] teamwork: volunteering")) << r.out;
    EXPECT_TRUE(
        r.has("[rescuer] teamwork: team for rescue with plan p: [[rescuer,[r1]],[doctor1,[r2]]]"))
        << r.out;
    EXPECT_FALSE(r.has("[doctor2] attended")) << r.out;
    EXPECT_EQ(r.count("[doctor1] attended"), 3) << r.out;
  }
}

TEST(Formation, AVolunteerThatDoesNotKnowThePlanIsIgnored) {
  Outcome r = rescue("formation_ignorant");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(r.has("[bdoctor] teamwork: volunteering")) << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue with plan p: [[rescuer,[r1]],[doctor2,[r2]]]"))
      << r.out;
  EXPECT_EQ(r.count("[doctor2] attended"), 3) << r.out;
}

TEST(Formation, FirstPlanNobodyCanCoverSecondPlanSucceeds) {
  Outcome r = rescue("alternative");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: no team covers [r9] for rescue with plan p_air")) << r.out;
  EXPECT_TRUE(
      r.has("plan p_air for rescue did not work (no_team_cover([r9])): trying the next plan"))
      << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue with plan p: [[rescuer,[r1]],[doctor1,[r2]]]"))
      << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished")) << r.out;
}

TEST(Formation, CheapestPolicyTakesTheLowestBid) {
  Outcome r = rescue("bids_cheapest");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue with plan p: [[rescuer,[r1]],[doctor2,[r2]]]"))
      << r.out;
  EXPECT_EQ(r.count("[doctor2] attended"), 3) << r.out;
}

TEST(Formation, EveryoneAnsweredFormationDoesNotWaitForTheDeadline) {
  // deadline(600000) at the rescuer (60 s real): with every agent answering (propose or
  // refuse), the team is formed at once; the whole run is far shorter than the deadline.
  Outcome r = rescue("formation_quick");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue with plan p: [[rescuer,[r1]],[doctor1,[r2]]]"))
      << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished")) << r.out;
}

TEST(Execution, EachItemGoesToTheClaimantWithTheLowestBid) {
  for (int i = 0; i < 2; ++i) {
    Outcome r = rescue("claims_by_bid");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(
        r.has("[rescuer] mission accomplished: "
              "[(injured(1)-doctor1),(injured(2)-doctor2),(injured(3)-doctor1)]"))
        << r.out;
  }
}

// ---------------------------------------------------------------- execution, termination

TEST(Execution, PrerequisitesOrderEveryItem) {
  Outcome r = rescue("execution");
  EXPECT_EQ(r.status, 0) << r.out;
  for (int k = 1; k <= 3; ++k) {
    const std::string item = "injured(" + std::to_string(k) + ")";
    const int found = r.line("[rescuer] found " + item);
    const int attended = r.line("] attended " + item);
    const int discharged = r.line("[rescuer] discharged " + item);
    ASSERT_GE(found, 0) << r.out;
    EXPECT_LT(found, attended) << item << "\n" << r.out;
    EXPECT_LT(attended, discharged) << item << "\n" << r.out;
    EXPECT_EQ(r.count("] attended " + item), 1) << item << "\n" << r.out;
    EXPECT_EQ(r.count("[rescuer] discharged " + item), 1) << item << "\n" << r.out;
  }
  // The doctors never search or discharge; the rescuer never attends.
  EXPECT_FALSE(r.has("[rescuer] attended")) << r.out;
  EXPECT_FALSE(r.has("[doctor1] found")) << r.out;
}

TEST(Termination, TheTeamIsToldAndEveryMemberEndsTheCycle) {
  Outcome r = rescue("execution");
  EXPECT_EQ(r.status, 0) << r.out;
  const int achieved = r.line("[rescuer] teamwork: task rescue achieved: telling the team");
  ASSERT_GE(achieved, 0) << r.out;
  EXPECT_GT(achieved, r.line("[rescuer] discharged injured(3)")) << r.out;
  for (const char* a : {"doctor1", "doctor2"}) {
    EXPECT_TRUE(r.has(std::string("[") + a + "] teamwork: task rescue ended: achieved")) << r.out;
    EXPECT_TRUE(r.has(std::string("[") + a + "] ended hook: rescue achieved")) << r.out;
  }
  EXPECT_TRUE(r.has("[rescuer] ended hook: rescue achieved")) << r.out;
}

// The rescuer's lines between "a1 begins"/"a3 begins" and the matching "ends": how many of
// its actions ran at once, at most.
int max_overlap(const Outcome& r) {
  int running = 0, most = 0;
  for (const auto& l : r.lines) {
    if (l.rfind("[rescuer] a", 0) != 0) continue;
    if (l.find(" begins") != std::string::npos) most = std::max(most, ++running);
    if (l.find(" ends") != std::string::npos) --running;
  }
  return most;
}

TEST(Execution, AMemberRunsIndependentActionsAtOnce) {
  Outcome r = rescue("lanes");
  EXPECT_EQ(r.status, 0) << r.out;
  // injured(1) is discharged while the search for injured(2) is still going on.
  ASSERT_GE(r.line("[rescuer] discharged injured(1)"), 0) << r.out;
  EXPECT_LT(r.line("[rescuer] discharged injured(1)"), r.line("[rescuer] found injured(2)"))
      << r.out;
  EXPECT_EQ(max_overlap(r), 2) << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished")) << r.out;
}

TEST(Execution, ActionsSharingAnExclusiveRequirementTakeTurns) {
  Outcome r = rescue("lanes_exclusive");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(max_overlap(r), 1) << r.out;
  EXPECT_GT(r.line("[rescuer] discharged injured(1)"), r.line("[rescuer] found injured(2)"))
      << r.out;
  for (int k = 1; k <= 3; ++k)
    EXPECT_EQ(r.count("[rescuer] discharged injured(" + std::to_string(k) + ")"), 1) << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished")) << r.out;
}

TEST(AlternativePlans, APlanThatFailsGivesWayToTheNext) {
  Outcome r = rescue("plan_failed");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.count("[doctor1] s2 on site(1) failed"), 2) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: plan p_shaky for rescue failed (attempts(s2,site(1),2))"))
      << r.out;
  EXPECT_LT(r.line("plan p_shaky for rescue did not work (plan_failed)"),
            r.line("[rescuer] teamwork: team for rescue with plan p:"))
      << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished")) << r.out;
}

// ---------------------------------------------------------------- repair

TEST(Repair, LostMemberStillCoveredTheTeamGoesOn) {
  Outcome r = rescue("repair_covered");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: member doctor2 lost")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: a2 on injured(2) returns to the pool")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: team for rescue still covers [r1,r2]: going on")) << r.out;
  EXPECT_EQ(r.count("call for proposals"), 1) << r.out;  // no formation again
  EXPECT_TRUE(
      r.has("[rescuer] mission accomplished: "
            "[(injured(1)-doctor1),(injured(2)-doctor1),(injured(3)-doctor1)]"))
      << r.out;
}

TEST(Repair, LostMemberNotCoveredFormationRunsAgain) {
  Outcome r = rescue("repair_reform");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("[doctor1] teamwork: leaving the team for rescue (body_down(link_lost))"))
      << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: team for rescue no longer covers [r2]: forming again"))
      << r.out;
  EXPECT_EQ(r.count("[doctor1] teamwork: volunteering"), 1)
      << r.out;  // not while its robot is down
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue repaired: [[rescuer,[r1]],[doctor2,[r2]]]"))
      << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] mission accomplished: "
            "[(injured(1)-doctor2),(injured(2)-doctor2),(injured(3)-doctor2)]"))
      << r.out;
}

TEST(Repair, ALossReportedTwiceAtOnceIsRepairedOnce) {
  Outcome r = teamd("tests/teamwork/projects/repair/twice.mas2j");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.count("[boss] teamwork: member x lost"), 1) << r.out;
  EXPECT_TRUE(r.has("[boss] teamwork: member x lost (first)")) << r.out;
  EXPECT_TRUE(r.has("[boss] team: [[boss,[]],[y,[r2]]]")) << r.out;
}

TEST(Repair, MemberLostBeliefDismissesTheMember) {
  Outcome r = rescue("repair_lost");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: member doctor1 lost (lost)")) << r.out;
  EXPECT_TRUE(r.has("[doctor1] teamwork: dismissed from the team for rescue (lost)")) << r.out;
  EXPECT_EQ(r.count("[doctor2] attended"), 3) << r.out;
  EXPECT_TRUE(r.has("[doctor1] teamwork: task rescue ended: achieved"))
      << r.out;  // ex-members told too
}

TEST(Repair, AMemberWhoseRobotComesBackRejoins) {
  Outcome r = rescue("repair_rejoin");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue still covers [r1,r2]: going on with "
            "[[rescuer,[r1]],[doctor2,[r2]]]"))
      << r.out;
  EXPECT_LT(r.line("[doctor1] teamwork: offering to rejoin"),
            r.line("[rescuer] teamwork: doctor1 rejoins"))
      << r.out;
  EXPECT_TRUE(r.has("[doctor1] teamwork: task rescue ended: achieved")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished")) << r.out;
  for (int k = 1; k <= 3; ++k)
    EXPECT_EQ(r.count("] attended injured(" + std::to_string(k) + ")"), 1) << r.out;
}

TEST(Repair, ALinkBackWithinTheGraceIsNoLoss) {
  Outcome r = rescue("repair_grace");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_LT(r.line("[world] robot of doctor1 disconnected"),
            r.line("[world] robot of doctor1 connected again"))
      << r.out;
  EXPECT_FALSE(r.has("leaving the team")) << r.out;
  EXPECT_FALSE(r.has("lost")) << r.out;
  EXPECT_EQ(r.count("call for proposals"), 1) << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission accomplished: [(injured(1)-doctor1),")) << r.out;
}

TEST(Repair, NobodyCanReplaceTheTaskIsImpossible) {
  Outcome r = rescue("repair_impossible");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(
      r.has("[rescuer] teamwork: team for rescue repaired: [[rescuer,[r1]],[doctor2,[r2]]]"))
      << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: member doctor2 lost")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: nobody can replace doctor2 for [r2]")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: task rescue impossible: telling the team")) << r.out;
  EXPECT_TRUE(r.has("[doctor1] teamwork: task rescue ended: impossible")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission impossible: uncovered([r2])")) << r.out;
}

TEST(Repair, InitiatorLosesItsRobotTheTeamIsToldImpossible) {
  Outcome r = rescue("repair_initiator");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("[rescuer] teamwork: team for rescue no longer covers [r1]: forming again"))
      << r.out;
  EXPECT_TRUE(r.has("[doctor1] teamwork: task rescue ended: impossible")) << r.out;
  EXPECT_TRUE(r.has("[doctor2] teamwork: task rescue ended: impossible")) << r.out;
  EXPECT_TRUE(r.has("[rescuer] mission impossible: uncovered([r1])")) << r.out;
  EXPECT_FALSE(r.has("no relevant plan")) << r.out;
}

}  // namespace

namespace {

// ---------------------------------------------------------------- the minesweepers example

TEST(Minesweepers, TheTeamClearsTheField) {
  Outcome r = teamd("examples/minesweepers/minesweepers.mas2j");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(
      r.has("plan detonate for clear_field did not work (no_team_cover([explosive_charge]))"))
      << r.out;
  EXPECT_TRUE(
      r.has("[sweeper] teamwork: team for clear_field with plan sweep: "
            "[[sweeper,[metal_detector]],[defuser1,[voltage_sensor]],[defuser2,[voltage_sensor]],"
            "[lifter,[robotic_arm]]]"))
      << r.out;
  for (int k = 1; k <= 5; ++k) {
    const std::string m = "m" + std::to_string(k);
    const int detected = r.line("[sweeper] detected " + m + " ");
    const int disarmed = r.line("[arena] defuser");
    ASSERT_GE(detected, 0) << r.out;
    EXPECT_GE(disarmed, 0) << r.out;
    EXPECT_LT(detected, r.line(" disarmed " + m)) << m << "\n" << r.out;
    EXPECT_LT(r.line(" disarmed " + m), r.line("[lifter] removed " + m)) << m << "\n" << r.out;
    EXPECT_EQ(r.count("[lifter] removed " + m), 1) << m << "\n" << r.out;
  }
  EXPECT_FALSE(r.has("BOOM")) << r.out;
  EXPECT_TRUE(r.has("[sweeper] field cleared: 5 mines removed, 0 armed, 0 disarmed left")) << r.out;
}

}  // namespace
