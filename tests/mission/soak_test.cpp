// The robot soak: the rescue mission, again and again, against three fake-nxt processes
// whose links drop at random moments (on average every 3 mission seconds) and whose frames
// are corrupted (1 in 100). Every run must complete with every patient found, attended and
// discharged exactly once, and no robot command lost or carried out twice: teamd's per-robot
// report (commands sent, done, failed, unfinished) against each fake NXT's own (commands it
// carried out, how many twice). The short form (two runs) is a CTest test; the long form is
// `scripts/soak MINUTES`, which sets TEAMD_SOAK_MINUTES. The last line is the figures.
#include <chrono>
#include <cstdlib>

#include "mission_run.h"
#include "raw_robots.h"

namespace teamd::mission_testing {
namespace {

constexpr const char* kFaults = "drop_every_s=3,corrupt_prob=0.01";
// The harsher mix of issue 14 (fake-nxt crashed in 6 of 26 missions under it).
constexpr const char* kHarshFaults =
    "drop_every_s=2,corrupt_prob=0.02,split=7,delay_ms=20,garbage_at=5,unknown_at=9,truncate_at=15,"
    "oversize_at=25,drop_prob=0.002";

struct Figures {
  int runs = 0, patients = 0, discharged = 0, losses = 0;
  long link_drops = 0, corrupted = 0, messages = 0, reconnects = 0, commands = 0,
       repeated_reports = 0;
  // The harsh soak: robots that came back once and vanished, the flooder's link resets,
  // fake-nxt crashes (no report or a non-zero exit), missions that did not end by themselves.
  long vanished = 0, flood_resets = 0, crashes = 0, stalls = 0;
};

long field(std::map<std::string, std::string>& f, const char* key) {
  return f.count(key) ? std::stol(f[key]) : -1;
}

// One mission; adds to `fig`; every loss is also a test failure with the run's output.
void soak_run(std::uint64_t seed, Figures& fig) {
  TempDir dir("soak-" + std::to_string(seed));
  Lab lab(seed, "teamd", kFaults);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", std::to_string(seed), write_project(dir, lab)});
  Mission m = finish(*teamd);
  lab.stop();
  ++fig.runs;
  const std::string context = "seed " + std::to_string(seed) + "\n" + m.out + m.err;
  int losses = 0;
  const auto loss = [&](bool ok, const std::string& what) {
    if (ok) return;
    ++losses;
    ADD_FAILURE() << what << "\n" << context;
  };
  loss(m.status == 0, "teamd exit status " + std::to_string(m.status));
  const auto summary = m.summary();
  loss(summary && (*summary)[0] == 4, "not every patient found");
  for (int k = 1; k <= 4; ++k) {
    const std::string id = "injured " + std::to_string(k) + " ";
    loss(m.count("FOUND " + id) == 1,
         id + "found " + std::to_string(m.count("FOUND " + id)) + " times");
    loss(m.count("ATTENDED " + id) == 1,
         id + "attended " + std::to_string(m.count("ATTENDED " + id)) + " times");
    loss(m.count("DISCHARGED " + id) == 1,
         id + "discharged " + std::to_string(m.count("DISCHARGED " + id)) + " times");
  }
  fig.patients += summary ? (*summary)[0] : 0;
  fig.discharged += m.count("DISCHARGED injured");
  const int preemptions = m.count("PREEMPTED: ");
  for (FakeRobot* r : {&lab.rescuer, &lab.doctor1, &lab.doctor2}) {
    auto f = report_fields(r->report());
    auto c = command_report(m.err, r->name());
    loss(!f.empty() && c.has_value(), r->name() + ": no report (fake-nxt exit status " +
                                          std::to_string(r->exit_status()) +
                                          ", stderr: " + r->process().err() + ")");
    if (f.empty() || !c) continue;
    loss(field(f, "executed_twice") == 0,
         r->name() + ": a command carried out twice: " + r->report());
    loss(field(f, "commands") == c->commands,
         r->name() + ": teamd sent " + std::to_string(c->commands) +
             " commands, the robot carried out " + f["commands"]);
    loss(c->unfinished == 0,
         r->name() + ": " + std::to_string(c->unfinished) + " commands unfinished at the end");
    // A command fails only when a doctor stops its robot to take a more severe patient.
    loss(c->failed <= (r == &lab.rescuer ? 0 : preemptions),
         r->name() + ": " + std::to_string(c->failed) + " commands failed");
    fig.link_drops += field(f, "fault_drops");
    fig.corrupted += field(f, "corrupted_frames");
    fig.messages += field(f, "messages_sent") + field(f, "messages_received");
    fig.repeated_reports += field(f, "reports_repeated");
    fig.reconnects += c->connections - 1;
    fig.commands += c->commands;
  }
  const auto rescuer = report_fields(lab.rescuer.report());
  loss(rescuer.count("removed") && rescuer.at("removed") == "[1,2,3,4]",
       "sheets left on the table: " + lab.rescuer.report());
  fig.losses += losses;
}

// The harsh mission: every robot under kHarshFaults; a fourth agent bound to a robot that
// floods PINGs and reads nothing; on every other run a doctor's robot killed after its first
// assignment and replaced by one that says HELLO and a bad frame, then vanishes (defect 1).
// Every patient must still be found, attended and discharged exactly once, by itself.
void harsh_run(std::uint64_t seed, Figures& fig) {
  TempDir dir("harsh-" + std::to_string(seed));
  Lab lab(seed, "teamd", kHarshFaults);
  ASSERT_TRUE(lab.start());
  PingFlooder flooder;
  ASSERT_FALSE(flooder.url().empty());
  std::string project = write_project(dir, lab);
  {
    std::ifstream in(project);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    std::ofstream(dir.file("bystander.asl")) << "// bound to a flooding robot; does nothing\n";
    text.insert(text.rfind('}'), "        bystander " + dir.file("bystander.asl") + " [nxt=\"" +
                                     flooder.url() +
                                     "\", nxt_name=\"Flooder\", nxt_role=\"doctor\"];\n");
    std::ofstream(project) << text;
  }
  auto teamd = start_teamd({"--seed", std::to_string(seed), project});
  std::string victim;
  std::unique_ptr<OneShotRobot> ghost;
  if (seed % 20 == 11 && teamd->wait_for("] ASSIGNED injured 1 ", kMissionMs)) {
    const std::string out = teamd->out();
    const auto at = out.find("] ASSIGNED injured 1 ");
    victim = out.substr(out.rfind('[', at) + 1, at - out.rfind('[', at) - 1);
    FakeRobot& robot = lab.robot_of(victim);
    const int port = std::stoi(robot.url().substr(robot.url().rfind(':') + 1));
    robot.kill();
    if (teamd->wait_for("LOST " + victim, kMissionMs))
      ghost = std::make_unique<OneShotRobot>(port, robot.name());
    ++fig.vanished;
  }
  Mission m = finish(*teamd, 3 * kMissionMs);
  for (FakeRobot* r : {&lab.rescuer, &lab.doctor1, &lab.doctor2})
    if (victim.empty() || r != &lab.robot_of(victim)) r->stop();
  ++fig.runs;
  const std::string context = "harsh seed " + std::to_string(seed) + "\n" + m.out + m.err;
  int losses = 0;
  const auto loss = [&](bool ok, const std::string& what) {
    if (ok) return;
    ++losses;
    ADD_FAILURE() << what << "\n" << context;
  };
  if (m.status != 0) ++fig.stalls;
  loss(m.status == 0, "teamd exit status " + std::to_string(m.status));
  const auto summary = m.summary();
  for (int k = 1; k <= 4; ++k) {
    const std::string id = "injured " + std::to_string(k) + " ";
    loss(m.count("FOUND " + id) == 1,
         id + "found " + std::to_string(m.count("FOUND " + id)) + " times");
    loss(m.count("ATTENDED " + id) == 1,
         id + "attended " + std::to_string(m.count("ATTENDED " + id)) + " times");
    loss(m.count("DISCHARGED " + id) == 1,
         id + "discharged " + std::to_string(m.count("DISCHARGED " + id)) + " times");
  }
  fig.patients += summary ? (*summary)[0] : 0;
  fig.discharged += m.count("DISCHARGED injured");
  for (FakeRobot* r : {&lab.rescuer, &lab.doctor1, &lab.doctor2}) {
    if (!victim.empty() && r == &lab.robot_of(victim)) continue;
    auto f = report_fields(r->report());
    if (f.empty() || r->exit_status() != 0) ++fig.crashes;
    loss(!f.empty() && r->exit_status() == 0,
         r->name() + ": fake-nxt crashed or gave no report (exit status " +
             std::to_string(r->exit_status()) + ", stderr: " + r->process().err() + ")");
    auto c = command_report(m.err, r->name());
    if (f.empty() || !c) continue;
    loss(field(f, "executed_twice") == 0,
         r->name() + ": a command carried out twice: " + r->report());
    loss(field(f, "commands") == c->commands,
         r->name() + ": teamd sent " + std::to_string(c->commands) +
             " commands, the robot carried out " + f["commands"]);
    fig.link_drops += field(f, "fault_drops");
    fig.corrupted += field(f, "corrupted_frames");
    fig.messages += field(f, "messages_sent") + field(f, "messages_received");
    fig.repeated_reports += field(f, "reports_repeated");
    fig.reconnects += c->connections - 1;
    fig.commands += c->commands;
  }
  for (std::size_t at = m.err.find("write queue full"); at != std::string::npos;
       at = m.err.find("write queue full", at + 1))
    ++fig.flood_resets;
  fig.losses += losses;
}

// Short form: two harsh missions (one with a vanishing robot). Long: scripts/soak --harsh.
TEST(RobotSoak, HarshFaultsVanishingAndFloodingRobots) {
  const char* minutes_env = std::getenv("TEAMD_SOAK_HARSH_MINUTES");
  const double minutes = minutes_env ? std::atof(minutes_env) : 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(minutes * 60);
  Figures fig;
  const char* seed_env = std::getenv("TEAMD_SOAK_SEED");
  std::uint64_t seed = seed_env ? std::strtoull(seed_env, nullptr, 10) : 1;
  do {
    harsh_run(seed, fig);
    seed += 10;
    if (minutes > 0) {
      std::fprintf(stderr,
                   "harsh soak: run %d done (seed %llu): %ld link drops, %ld crashes, %ld stalls, "
                   "%d losses\n",
                   fig.runs, static_cast<unsigned long long>(seed - 10), fig.link_drops,
                   fig.crashes, fig.stalls, fig.losses);
    }
  } while (minutes > 0 ? std::chrono::steady_clock::now() < end : fig.runs < 2);
  EXPECT_GT(fig.link_drops, 10 * fig.runs);
  EXPECT_GT(fig.vanished, 0);
  EXPECT_EQ(fig.crashes, 0);
  EXPECT_EQ(fig.stalls, 0);
  EXPECT_EQ(fig.losses, 0);
  std::printf(
      "HARSH SOAK: %d missions, %.0f minutes asked; faults injected: %ld link drops, %ld corrupted "
      "frames; "
      "%ld reconnects, %ld messages, %ld robot commands, %ld FOUND reports repeated; %ld robots "
      "vanished, "
      "%ld flooder link resets; %d patients found, %d discharged; crashes: %ld, stalls: %ld, "
      "losses: %d\n",
      fig.runs, minutes, fig.link_drops, fig.corrupted, fig.reconnects, fig.messages, fig.commands,
      fig.repeated_reports, fig.vanished, fig.flood_resets, fig.patients, fig.discharged,
      fig.crashes, fig.stalls, fig.losses);
}

TEST(RobotSoak, TheMissionCompletesWithLinksDroppingAndFramesCorrupted) {
  const char* minutes_env = std::getenv("TEAMD_SOAK_MINUTES");
  const double minutes = minutes_env ? std::atof(minutes_env) : 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(minutes * 60);
  Figures fig;
  const char* seed_env = std::getenv("TEAMD_SOAK_SEED");  // to replay a run the soak reported
  std::uint64_t seed = seed_env ? std::strtoull(seed_env, nullptr, 10) : 1;
  do {
    soak_run(seed, fig);
    seed += 10;
    if (minutes > 0) {
      std::fprintf(
          stderr,
          "soak: run %d done (seed %llu): %ld link drops, %ld corrupted frames so far, %d losses\n",
          fig.runs, static_cast<unsigned long long>(seed - 10), fig.link_drops, fig.corrupted,
          fig.losses);
    }
  } while (minutes > 0 ? std::chrono::steady_clock::now() < end : fig.runs < 2);
  // The faults really happened (a soak without them proves nothing).
  EXPECT_GT(fig.link_drops, 10 * fig.runs);
  EXPECT_GT(fig.corrupted, 0);
  EXPECT_GT(fig.repeated_reports, 0);  // a resent search got its FOUND reports again
  EXPECT_EQ(fig.losses, 0);
  std::printf(
      "SOAK: %d missions, %.0f minutes asked; faults injected: %ld link drops, %ld corrupted "
      "frames; "
      "%ld reconnects, %ld messages, %ld robot commands, %ld FOUND reports repeated; "
      "%d patients found, %d discharged; losses: %d\n",
      fig.runs, minutes, fig.link_drops, fig.corrupted, fig.reconnects, fig.messages, fig.commands,
      fig.repeated_reports, fig.patients, fig.discharged, fig.losses);
}

}  // namespace
}  // namespace teamd::mission_testing
