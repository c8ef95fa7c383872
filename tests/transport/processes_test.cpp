// Two teamd processes through a real Mosquitto broker on a loopback port: an agent created
// on the other host (teamd.create_agent_at), and the directory facilitator shared by the
// hosts (.df_register on one, .df_subscribe and .df_search on the other).
#if defined(TEAMD_HAVE_MQTT) && defined(FAKE_NXT_BINARY)
#include "../mission/mission_run.h"
#include "broker_fixture.h"

namespace teamd::transport_testing {
namespace {

using mission_testing::ChildProcess;
using mission_testing::TempDir;

// The project of hosts a (alice) and b (bob), each agent's source given.
std::string write_two_hosts(const TempDir& dir, const Broker& broker, const std::string& alice,
                            const std::string& bob) {
  std::ofstream(dir.file("alice.asl")) << alice;
  std::ofstream(dir.file("bob.asl")) << bob;
  const std::string path = dir.file("two.mas2j");
  std::ofstream(path) << "MAS two {\n    infrastructure: MQTT(broker(\"" << broker.url()
                      << "\"))\n    agents: alice alice.asl at \"a\"; bob bob.asl at \"b\";\n}\n";
  return path;
}

std::unique_ptr<ChildProcess> start_host_process(const std::string& host,
                                                 const std::string& project) {
  return std::make_unique<ChildProcess>(std::vector<std::string>{
      mission_testing::teamd_binary(), "--max-time", "30", "--host", host, project});
}

bool has_line(const std::string& out, const std::string& line) {
  return ("\n" + out).find("\n" + line + "\n") != std::string::npos;
}

// Hosts a and b of the project run to the end (a within 40 s, then b within 20 s), each
// expected to end with status 0; `both` is their output for the failure messages.
struct TwoHostRun {
  std::unique_ptr<ChildProcess> a, b;
  std::string both;
};
TwoHostRun run_hosts_a_and_b(const std::string& project) {
  TwoHostRun run{start_host_process("a", project), start_host_process("b", project), {}};
  auto sa = run.a->wait_exit(40000);
  auto sb = run.b->wait_exit(20000);
  mission_testing::drain(*run.a);
  mission_testing::drain(*run.b);
  run.both = run.a->out() + run.a->err() + "----\n" + run.b->out() + run.b->err();
  EXPECT_TRUE(sa && *sa == 0) << run.both;
  EXPECT_TRUE(sb && *sb == 0) << run.both;
  return run;
}

TEST(TwoProcesses, AnAgentCreatedOnTheOtherHostStartsThereGetsMessagesAndIsNamedOnBoth) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  TempDir dir("create-at");
  std::ofstream(dir.file("dave.asl"))
      << "value(7).\n!hello.\n+!hello <- .print(\"started\"); .wait(300); .send(alice, tell, "
         "up).\n+bye[source(alice)] <- .all_names(L); .sort(L, S); .print(\"b sees \", S); "
         ".send(alice, tell, done).\n";
  const std::string project = write_two_hosts(
      dir, broker,
      "!go.\n+!go <- teamd.create_agent_at(b, dave, \"dave.asl\").\n"
      "+up[source(dave)] <- .all_names(L); .sort(L, S); .print(\"a sees \", S);\n"
      "    .send(dave, askOne, value(_), value(V)); .print(\"dave says \", V); .send(dave, tell, "
      "bye).\n+done[source(dave)] <- .stopMAS.\n",
      "// b's own agent\n");
  const TwoHostRun run = run_hosts_a_and_b(project);
  const auto &a = run.a, &b = run.b;
  const std::string& both = run.both;
  EXPECT_TRUE(has_line(b->out(), "[dave] started")) << both;
  EXPECT_TRUE(has_line(a->out(), "[alice] a sees [alice,bob,dave]")) << both;
  EXPECT_TRUE(has_line(a->out(), "[alice] dave says 7")) << both;
  EXPECT_TRUE(has_line(b->out(), "[dave] b sees [alice,bob,dave]")) << both;
  EXPECT_EQ(a->out().find("[dave]"), std::string::npos) << both;  // dave runs on b only
}

TEST(TwoProcesses, TheDirectoryFacilitatorIsSharedByTheHosts) {
  Broker broker;
  ASSERT_TRUE(broker.start());
  TempDir dir("df");
  const std::string project = write_two_hosts(
      dir, broker,
      "!go.\n+!go <- .df_subscribe(\"shop\").\n"
      "+provider(P, \"shop\")[source(df)] <- .df_search(\"shop\", L); .print(\"providers \", L);\n"
      "    .send(P, achieve, sell).\n"
      "+sold[source(S)] <- .print(\"sold by \", S); .df_search(\"none\", N); .print(\"none \", "
      "N); .stopMAS.\n",
      "!reg.\n+!reg <- .wait(500); .df_register(\"shop\"); .df_search(\"shop\", L); "
      ".print(\"here \", L).\n"
      "+!sell[source(A)] <- .send(A, tell, sold).\n");
  const TwoHostRun run = run_hosts_a_and_b(project);
  const auto &a = run.a, &b = run.b;
  const std::string& both = run.both;
  EXPECT_TRUE(has_line(b->out(), "[bob] here [bob]")) << both;
  EXPECT_TRUE(has_line(a->out(), "[alice] providers [bob]")) << both;
  EXPECT_TRUE(has_line(a->out(), "[alice] sold by bob")) << both;
  EXPECT_TRUE(has_line(a->out(), "[alice] none []")) << both;
}

}  // namespace
}  // namespace teamd::transport_testing
#endif
