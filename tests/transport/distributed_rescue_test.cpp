// The rescue mission split over hosts, each a real teamd process, through a real Mosquitto
// broker on a loopback port, the robots fake-nxt processes over loopback TCP: the rescuer
// (and its robot) on host base, each doctor on a host of its own, an operator on the laptop.
// Whole, with a doctor's process killed (-9), with the broker stopped and started again,
// and with a flaky TCP proxy between one doctor's host and the broker.
#if defined(TEAMD_HAVE_MQTT) && defined(FAKE_NXT_BINARY)
#include "../mission/mission_run.h"
#include "broker_fixture.h"
#include "flaky_proxy.h"

namespace teamd::transport_testing {
namespace {

using mission_testing::ChildProcess;
using mission_testing::finish;
using mission_testing::Lab;
using mission_testing::Mission;
using mission_testing::TempDir;

// The project every host runs: the same file, each agent placed with `at`.
std::string write_hosts_project(const TempDir& dir, Lab& lab, const std::string& broker_url) {
  const std::string agents = std::string(TEAMD_SOURCE_DIR) + "/agents/";
  const std::string path = dir.file("rescue_hosts.mas2j");
  std::ofstream(dir.file("operator.asl"))
      << "// On the laptop: who is there once the mission runs.\n!look.\n"
         "+!look <- .wait(500); .all_names(L); .sort(L, S); .print(\"agents: \", S).\n";
  std::ofstream out(path);
  const auto agent = [&](const char* name, const char* file, mission_testing::FakeRobot& robot,
                         const char* role, const char* host) {
    out << "        " << name << " " << agents << file << " [nxt=\"" << robot.url()
        << "\", nxt_name=\"" << robot.name() << "\", nxt_profile=\"teamd\", nxt_role=\"" << role
        << "\"] at \"" << host << "\";\n";
  };
  out << "// Written by tests/transport: the rescue over four hosts and an MQTT broker.\n"
      << "MAS rescue_hosts {\n    infrastructure: MQTT(broker(\"" << broker_url
      << "\"))\n    agents:\n";
  agent("rescuer", "rescuer.asl", lab.rescuer, "rescuer", "base");
  agent("doctor1", "doctor.asl", lab.doctor1, "doctor", "pi1");
  agent("doctor2", "doctor.asl", lab.doctor2, "doctor", "pi2");
  out << "        operator " << dir.file("operator.asl") << " at \"laptop\";\n}\n";
  return path;
}

std::unique_ptr<ChildProcess> start_host(const std::string& host, const std::string& project,
                                         const std::string& speed, const std::string& broker = "") {
  std::vector<std::string> argv = {mission_testing::teamd_binary(),
                                   "--threads",
                                   "1",
                                   "--speed",
                                   speed,
                                   "--max-time",
                                   "150",
                                   "--seed",
                                   "1",
                                   "--host",
                                   host};
  if (!broker.empty()) argv.insert(argv.end(), {"--broker", broker});
  argv.push_back(project);
  return std::make_unique<ChildProcess>(argv);
}

struct Hosts {
  std::map<std::string, std::unique_ptr<ChildProcess>> p;
  ChildProcess& operator[](const std::string& h) { return *p.at(h); }
  std::string dump() {
    std::string text;
    for (auto& [h, c] : p) text += "---- " + h + "\n" + c->out() + c->err();
    return text;
  }
};

Hosts start_all(const std::string& project, const std::string& speed,
                const std::string& proxied_host = "", const std::string& proxy_url = "") {
  Hosts hosts;
  for (const char* h : {"base", "pi1", "pi2", "laptop"})
    hosts.p[h] = start_host(h, project, speed, h == proxied_host ? proxy_url : "");
  return hosts;
}

// Every outcome counted on the rescuer's host: each injured found, attended, discharged once.
void expect_everyone_rescued_once(const Mission& m) {
  ASSERT_TRUE(m.summary()) << m.out << m.err;
  EXPECT_EQ(*m.summary(), (std::array<int, 3>{4, 4, 4})) << m.out;
  for (int k = 1; k <= 4; ++k) {
    const std::string id = "injured " + std::to_string(k) + " ";
    EXPECT_EQ(m.count("FOUND " + id), 1) << id << m.out;
    EXPECT_EQ(m.count("ATTENDED " + id), 1) << id << m.out;
    EXPECT_EQ(m.count("DISCHARGED " + id), 1) << id << m.out;
  }
  EXPECT_FALSE(m.has("MISSION IMPOSSIBLE")) << m.out;
  EXPECT_FALSE(m.has("MISSION FAILED")) << m.out;
}

// The other hosts end after the rescuer's .stopMAS, with its status.
void expect_hosts_end(Hosts& hosts, const std::vector<std::string>& names, int status) {
  for (const std::string& h : names) {
    auto st = hosts[h].wait_exit(20000);
    EXPECT_TRUE(st && *st == status) << h << " " << (st ? *st : -1) << "\n" << hosts.dump();
  }
}

TEST(DistributedRescue, FourHostsFindAttendAndDischargeEveryone) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  TempDir dir("hosts-whole");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  Hosts hosts = start_all(write_hosts_project(dir, lab, broker.url()), "10");
  Mission m = finish(hosts["base"], 120000);
  EXPECT_EQ(m.status, 0) << hosts.dump();
  expect_everyone_rescued_once(m);
  expect_hosts_end(hosts, {"pi1", "pi2", "laptop"}, 0);
  EXPECT_TRUE(hosts["pi1"].out().find("[doctor1] told by the team: mission achieved") !=
              std::string::npos)
      << hosts.dump();
  EXPECT_TRUE(hosts["pi2"].out().find("[doctor2] told by the team: mission achieved") !=
              std::string::npos)
      << hosts.dump();
  EXPECT_TRUE(hosts["laptop"].out().find("[operator] agents: [doctor1,doctor2,operator,rescuer]") !=
              std::string::npos)
      << hosts.dump();
  // Each robot connected on its own agent's host only.
  EXPECT_NE(m.err.find("nxt Rescuer:"), std::string::npos) << m.err;
  EXPECT_EQ(m.err.find("nxt Doctor1:"), std::string::npos) << m.err;
  lab.stop();
}

TEST(DistributedRescue, ADoctorsProcessKilledTheTeamRepairsAndCompletes) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  TempDir dir("hosts-kill");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  Hosts hosts = start_all(write_hosts_project(dir, lab, broker.url()), "10");
  // The doctor that takes the first patient: killed on its way there.
  std::string victim;
  for (int i = 0; i < 1200 && victim.empty(); ++i) {
    if (hosts["pi1"].out().find("] ASSIGNED injured 1 ") != std::string::npos)
      victim = "doctor1";
    else if (hosts["pi2"].out().find("] ASSIGNED injured 1 ") != std::string::npos)
      victim = "doctor2";
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(victim.empty()) << hosts.dump();
  const std::string victim_host = victim == "doctor1" ? "pi1" : "pi2";
  hosts[victim_host].kill(SIGKILL);
  Mission m = finish(hosts["base"], 120000);
  EXPECT_EQ(m.status, 0) << hosts.dump();
  // Lost through the loss percept (member_lost, from the host's will), not a missed heartbeat.
  EXPECT_GE(m.line("LOST " + victim + " (lost)"), 0) << m.out;
  ASSERT_TRUE(m.summary()) << hosts.dump();
  EXPECT_EQ(*m.summary(), (std::array<int, 3>{4, 4, 4})) << m.out;
  EXPECT_EQ(m.count("DISCHARGED injured"), 4) << m.out;
  expect_hosts_end(hosts, {victim_host == "pi1" ? "pi2" : "pi1", "laptop"}, 0);
  lab.stop();
}

TEST(DistributedRescue, TheBrokerStoppedAndStartedAgainLosesAndRepeatsNothing) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  TempDir dir("hosts-broker");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  // The agents' clocks slower than the robots' (20): the team's heartbeat (6 s of mission
  // time, 3 s here) outlasts the broker's outage and the reconnections.
  Hosts hosts = start_all(write_hosts_project(dir, lab, broker.url()), "2");
  ASSERT_TRUE(hosts["base"].wait_for("FOUND injured 2 ", 120000)) << hosts.dump();
  broker.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_TRUE(broker.start());
  Mission m = finish(hosts["base"], 150000);
  EXPECT_EQ(m.status, 0) << hosts.dump();
  expect_everyone_rescued_once(m);
  EXPECT_FALSE(m.has("LOST")) << m.out;
  expect_hosts_end(hosts, {"pi1", "pi2", "laptop"}, 0);
  lab.stop();
}

// The fake robots' speed (mission_run.h reads it): the agents' by default.
struct RobotSpeed {
  explicit RobotSpeed(const char* speed) { ::setenv("TEAMD_SOAK_SPEED", speed, 1); }
  ~RobotSpeed() { ::unsetenv("TEAMD_SOAK_SPEED"); }
};

TEST(DistributedRescue, AFlakyConnectionDelayedStalledAndCutTheMissionCompletes) {
  RobotSpeed robots("5");  // the mission lasts long enough (some 13 s) for the whole script
  Broker broker;
  ASSERT_TRUE(broker.start());
  FlakyProxy proxy(broker.port());
  TempDir dir("hosts-proxy");
  Lab lab(1);
  ASSERT_TRUE(lab.start());
  Hosts hosts = start_all(write_hosts_project(dir, lab, broker.url()), "5", "pi2", proxy.url());
  ASSERT_TRUE(hosts["base"].wait_for("FOUND injured 1 ", 120000)) << hosts.dump();
  proxy.delay(80);  // every chunk both ways 80 ms late
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  proxy.delay(0);
  proxy.stall(true);  // nothing through for a while: shorter than the keepalive's limit
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  proxy.stall(false);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  proxy.cut();  // the connection closed: pi2's will; it reconnects
  Mission m = finish(hosts["base"], 150000);
  EXPECT_EQ(m.status, 0) << hosts.dump();
  ASSERT_TRUE(m.summary()) << hosts.dump();
  // Nothing lost, nothing twice. The cut makes pi2 gone for the others (its will): doctor2
  // is lost and the team repairs; when pi2 comes back it is told, doctor2 leaves the team
  // (member_lost(doctor2) at doctor2) and what it did meanwhile does not count.
  expect_everyone_rescued_once(m);
  // The cut closes pi2's connection: the broker sends its will at once, the others believe
  // it 300 ms later, pi2 reconnects a second or two later: it is always counted lost (the
  // doctors' teamwork lines are off: teamwork_quiet).
  EXPECT_GE(m.line("LOST doctor2"), 0) << m.out;
  EXPECT_NE(hosts["pi2"].err().find("teamd: host pi2 was counted lost by"), std::string::npos)
      << hosts.dump();
  std::printf("proxy: %d chunks delayed, %d connections\n", proxy.delayed_chunks(),
              proxy.connections());
  EXPECT_GT(proxy.delayed_chunks(), 0);  // the script ran: delayed, stalled, cut
  EXPECT_EQ(proxy.stalls(), 1);
  EXPECT_EQ(proxy.cuts(), 1);
  // pi2's first connection, its reconnection after the cut, its new incarnation's.
  EXPECT_GE(proxy.connections(), 3) << hosts.dump();
  expect_hosts_end(hosts, {"pi1", "pi2", "laptop"}, 0);
  lab.stop();
}

}  // namespace
}  // namespace teamd::transport_testing
#endif
