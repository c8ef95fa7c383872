// The rescue mission (agents/rescue.mas2j) end to end with the real teamd binary: against
// in-process fake NXTs, against three fake-nxt processes over loopback TCP (teamd and legacy
// profiles). Every injured person found, attended and discharged once; discharges while the
// search goes on; the more severe patient preempts and the abandoned one goes to the next
// free doctor; the same seed gives the same world.
#include "mission_run.h"

namespace teamd::mission_testing {
namespace {

// The FOUND lines without their mission time: what the rescuer's robot saw, and where.
std::vector<std::string> finds(const Mission& m) {
  std::vector<std::string> out;
  for (const auto& l : m.lines) {
    const auto at = l.find("FOUND injured");
    if (at != std::string::npos) out.push_back(l.substr(at));
  }
  return out;
}

// Colour of injured K from its FOUND line ("FOUND injured 2 at (170,114), navy sheet: ...").
std::string colour_of(const Mission& m, int k) {
  const std::regex re("FOUND injured " + std::to_string(k) +
                      R"( at \([0-9.-]+,[0-9.-]+\), ([a-z_]+) sheet)");
  std::smatch sm;
  if (!std::regex_search(m.out, sm, re)) return "";
  return sm[1];
}

void expect_everyone_rescued_once(const Mission& m, int patients) {
  ASSERT_TRUE(m.summary()) << m.out << m.err;
  EXPECT_EQ((*m.summary()), (std::array<int, 3>{patients, patients, patients})) << m.out;
  for (int k = 1; k <= patients; ++k) {
    const std::string id = "injured " + std::to_string(k) + " ";
    EXPECT_EQ(m.count("FOUND " + id), 1) << id << m.out;
    EXPECT_EQ(m.count("ATTENDED " + id), 1) << id << m.out;
    EXPECT_EQ(m.count("DISCHARGED " + id), 1) << id << m.out;
    EXPECT_LT(m.line("FOUND " + id), m.line("ATTENDED " + id)) << id << m.out;
    EXPECT_LT(m.line("ATTENDED " + id), m.line("DISCHARGED " + id)) << id << m.out;
  }
  EXPECT_FALSE(m.has("MISSION IMPOSSIBLE")) << m.out;
  EXPECT_FALSE(m.has("MISSION FAILED")) << m.out;
  EXPECT_TRUE(m.has("[doctor1] told by the team: mission achieved")) << m.out;
  EXPECT_TRUE(m.has("[doctor2] told by the team: mission achieved")) << m.out;
}

// A discharge happens while the search is still going on (not all at the end).
void expect_discharge_during_search(const Mission& m) {
  const int first_discharge = m.line("DISCHARGED injured");
  ASSERT_GE(first_discharge, 0) << m.out;
  EXPECT_LT(first_discharge, m.line("search over: nobody else on the table")) << m.out;
}

// "PREEMPTED: D leaves injured J for the more severe injured K": K is more severe than J, and
// J is then attended by the first doctor to become free after that (the next free doctor).
void expect_preemption(const Mission& m) {
  static const std::regex re(
      R"(PREEMPTED: (doctor[0-9]) leaves injured ([0-9]+) for the more severe injured ([0-9]+))");
  std::smatch sm;
  ASSERT_TRUE(std::regex_search(m.out, sm, re)) << "no preemption\n" << m.out;
  const std::string leaver = sm[1];
  const int left = std::stoi(sm[2]), taken = std::stoi(sm[3]);
  EXPECT_GT(severity_of(colour_of(m, taken)), severity_of(colour_of(m, left))) << m.out;
  const int preempted_at =
      m.line("[" + leaver + "] PREEMPT: leaving injured " + std::to_string(left) + " ");
  ASSERT_GE(preempted_at, 0) << m.out;
  EXPECT_GT(
      m.line("[" + leaver + "] ASSIGNED injured " + std::to_string(taken) + " ", preempted_at),
      preempted_at)
      << m.out;
  // The next doctor to finish a patient after the preemption is the one that attends J.
  const int next_free = m.line("ATTENDED injured", preempted_at);
  ASSERT_GE(next_free, 0) << m.out;
  static const std::regex by(R"(ATTENDED injured [0-9]+ by (doctor[0-9]))");
  std::smatch bm;
  ASSERT_TRUE(std::regex_search(m.lines[static_cast<std::size_t>(next_free)], bm, by)) << m.out;
  const auto who = m.attended_by();
  ASSERT_TRUE(who.count(left)) << m.out;
  EXPECT_EQ(who.at(left), std::string(bm[1])) << m.out;
  EXPECT_GT(
      m.line("[" + who.at(left) + "] ASSIGNED injured " + std::to_string(left) + " ", next_free),
      next_free)
      << m.out;
  // The summary says who left whom, and who attended them in the end.
  EXPECT_TRUE(m.has("[rescuer] injured " + std::to_string(left) + " (")) << m.out;
  EXPECT_TRUE(m.has(leaver + " left them at ")) << m.out;
  EXPECT_TRUE(m.has("preemptions: 1")) << m.out;
}

Mission in_process(const std::string& seed, const std::string& project = "agents/rescue.mas2j") {
  auto teamd =
      start_teamd({"--fake-nxt", "--seed", seed, std::string(TEAMD_SOURCE_DIR) + "/" + project});
  return finish(*teamd);
}

TEST(RescueInProcess, EveryoneRescuedOnceAndTheMoreSeverePreempts) {
  Mission m = in_process("1");
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  expect_everyone_rescued_once(m, 4);
  expect_discharge_during_search(m);
  expect_preemption(m);
}

TEST(RescueInProcess, TheSameSeedGivesTheSameWorld) {
  // The robots' world runs in fixed simulation steps from the seed: the same sheets are seen
  // at the same places in the same order. (Which doctor wins a claim may differ from run to
  // run: the agents' schedule follows the real clock. The outcome does not.)
  Mission a = in_process("1"), b = in_process("1");
  ASSERT_EQ(finds(a).size(), 4u) << a.out;
  EXPECT_EQ(finds(a), finds(b)) << a.out << b.out;
  ASSERT_TRUE(a.summary() && b.summary()) << a.out << b.out;
  EXPECT_EQ(*a.summary(), *b.summary());
  EXPECT_EQ(a.count("PREEMPTED"), b.count("PREEMPTED"));
}

TEST(RescueOverTcp, ThreeFakeNxtProcessesEveryoneRescuedOnce) {
  TempDir dir("tcp");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab)});
  Mission m = finish(*teamd);
  lab.stop();
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  expect_everyone_rescued_once(m, 4);
  expect_discharge_during_search(m);
  expect_preemption(m);
  // The same world as the in-process fakes with the same seed.
  EXPECT_EQ(finds(m), finds(in_process("1"))) << m.out;
  // The robots' side: every command carried out once; the operator took every sheet away.
  for (FakeRobot* r : {&lab.rescuer, &lab.doctor1, &lab.doctor2}) {
    auto f = report_fields(r->report());
    ASSERT_FALSE(f.empty()) << r->name() << " printed no report: " << r->process().out();
    EXPECT_EQ(f["executed_twice"], "0") << r->report();
    auto c = command_report(m.err, r->name());
    ASSERT_TRUE(c) << m.err;
    EXPECT_EQ(std::to_string(c->commands), f["commands"]) << r->report() << "\n" << m.err;
    EXPECT_EQ(c->unfinished, 0) << m.err;
  }
  EXPECT_EQ(report_fields(lab.rescuer.report())["reported"], "[1,2,3,4]") << lab.rescuer.report();
  EXPECT_EQ(report_fields(lab.rescuer.report())["removed"], "[1,2,3,4]") << lab.rescuer.report();
}

// The 2012 programs' wire and strings. The 2012 rescuer reports only Red and Navy sheets
// (../shared/reference/original-system.md: a fact of that robot, not one of its defects),
// so its mission is the three people it can see; it completes, none twice.
TEST(RescueOverTcp, LegacyRobotsCompleteTheMission) {
  TempDir dir("legacy");
  Lab lab(1, "legacy");
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab, "legacy")});
  Mission m = finish(*teamd);
  lab.stop();
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  expect_everyone_rescued_once(m, 3);
  EXPECT_FALSE(m.has("green sheet")) << m.out;
  EXPECT_TRUE(m.has("[rescuer] task rescue ended: achieved")) << m.out;
  EXPECT_EQ(m.count("red sheet"), 2) << m.out;
  EXPECT_EQ(m.count("navy sheet"), 1) << m.out;
}

}  // namespace
}  // namespace teamd::mission_testing
