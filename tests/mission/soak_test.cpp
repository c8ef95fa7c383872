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

namespace teamd::mission_testing {
namespace {

constexpr const char* kFaults = "drop_every_s=3,corrupt_prob=0.01";

struct Figures {
  int runs = 0, patients = 0, discharged = 0, losses = 0;
  long link_drops = 0, corrupted = 0, messages = 0, reconnects = 0, commands = 0, repeated_reports = 0;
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
    loss(m.count("FOUND " + id) == 1, id + "found " + std::to_string(m.count("FOUND " + id)) + " times");
    loss(m.count("ATTENDED " + id) == 1, id + "attended " + std::to_string(m.count("ATTENDED " + id)) + " times");
    loss(m.count("DISCHARGED " + id) == 1, id + "discharged " + std::to_string(m.count("DISCHARGED " + id)) + " times");
  }
  fig.patients += summary ? (*summary)[0] : 0;
  fig.discharged += m.count("DISCHARGED injured");
  const int preemptions = m.count("PREEMPTED: ");
  for (FakeRobot* r : {&lab.rescuer, &lab.doctor1, &lab.doctor2}) {
    auto f = report_fields(r->report());
    auto c = command_report(m.err, r->name());
    loss(!f.empty() && c.has_value(), r->name() + ": no report (fake-nxt exit status " +
                                          std::to_string(r->exit_status()) + ", stderr: " + r->process().err() + ")");
    if (f.empty() || !c) continue;
    loss(field(f, "executed_twice") == 0, r->name() + ": a command carried out twice: " + r->report());
    loss(field(f, "commands") == c->commands,
         r->name() + ": teamd sent " + std::to_string(c->commands) + " commands, the robot carried out " + f["commands"]);
    loss(c->unfinished == 0, r->name() + ": " + std::to_string(c->unfinished) + " commands unfinished at the end");
    // A command fails only when a doctor stops its robot to take a more severe patient.
    loss(c->failed <= (r == &lab.rescuer ? 0 : preemptions), r->name() + ": " + std::to_string(c->failed) + " commands failed");
    fig.link_drops += field(f, "fault_drops");
    fig.corrupted += field(f, "corrupted_frames");
    fig.messages += field(f, "messages_sent") + field(f, "messages_received");
    fig.repeated_reports += field(f, "reports_repeated");
    fig.reconnects += c->connections - 1;
    fig.commands += c->commands;
  }
  const auto rescuer = report_fields(lab.rescuer.report());
  loss(rescuer.count("removed") && rescuer.at("removed") == "[1,2,3,4]", "sheets left on the table: " + lab.rescuer.report());
  fig.losses += losses;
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
      std::fprintf(stderr, "soak: run %d done (seed %llu): %ld link drops, %ld corrupted frames so far, %d losses\n",
                   fig.runs, static_cast<unsigned long long>(seed - 10), fig.link_drops, fig.corrupted, fig.losses);
    }
  } while (minutes > 0 ? std::chrono::steady_clock::now() < end : fig.runs < 2);
  // The faults really happened (a soak without them proves nothing).
  EXPECT_GT(fig.link_drops, 10 * fig.runs);
  EXPECT_GT(fig.corrupted, 0);
  EXPECT_GT(fig.repeated_reports, 0);  // a resent search got its FOUND reports again
  EXPECT_EQ(fig.losses, 0);
  std::printf("SOAK: %d missions, %.0f minutes asked; faults injected: %ld link drops, %ld corrupted frames; "
              "%ld reconnects, %ld messages, %ld robot commands, %ld FOUND reports repeated; "
              "%d patients found, %d discharged; losses: %d\n",
              fig.runs, minutes, fig.link_drops, fig.corrupted, fig.reconnects, fig.messages, fig.commands,
              fig.repeated_reports, fig.patients, fig.discharged, fig.losses);
}

}  // namespace
}  // namespace teamd::mission_testing
