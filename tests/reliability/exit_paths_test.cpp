// Issue 14, defects 9 and 11, with the real teamd binary: every way teamd stops (.stopMAS,
// --max-time, SIGHUP, a robot given up) tells each connected robot to stop its motors (HALT)
// before the link closes; a closed stdout pipe or /dev/full ends teamd with status 1 and a
// message instead of death by SIGPIPE (141) or status 0; load-time mistakes are status 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "process_fixture.h"

namespace teamd::reliability {
namespace {

// A shell command's status and its combined output.
std::pair<int, std::string> shell(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(("bash -c '" + command + "' 2>&1").c_str(), "r");
  if (!pipe) return {-1, ""};
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int raw = ::pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

// One doctor agent bound to a fake-nxt process; `body` is what it does once connected.
struct OneRobot {
  explicit OneRobot(const std::string& body, const std::string& options = "")
      : fake("doctor", "Doctor1", "5") {
    dir.write("doctor.asl", "+nxt_connected(R) <- .print(\"connected \", R); " + body +
                                ".\n"
                                "+!drive <- goto(200, 200).\n");
    mas2j = dir.write("one.mas2j", "MAS one { agents: doctor doctor.asl [nxt=\"" + fake.url +
                                       "\", nxt_name=\"Doctor1\", nxt_role=\"doctor\"" + options +
                                       "]; }\n");
  }
  // SIGTERM to the fake; its report line.
  std::string fake_report() {
    fake.child.kill(SIGTERM);
    fake.child.wait_exit(5000);
    wait_for_end_of_output(fake.child);
    return fake.child.out();
  }
  FakeNxtProcess fake;
  MissionDir dir;
  std::string mas2j;
};

TEST(Halt, stop_mas_halts_the_robot_before_closing) {
  OneRobot r("!!drive; .wait(300); .stopMAS");
  ChildProcess teamd(teamd_args({r.mas2j, "--max-time", "30"}));
  const auto status = teamd.wait_exit(30000);
  ASSERT_TRUE(status) << describe(teamd);
  EXPECT_EQ(*status, 0) << describe(teamd);
  EXPECT_NE(r.fake_report().find(" halts=1 "), std::string::npos)
      << describe(r.fake.child, "fake-nxt");
}

TEST(Halt, max_time_halts_the_robot_before_closing) {
  OneRobot r("!!drive");
  ChildProcess teamd(teamd_args({r.mas2j, "--max-time", "2"}));
  const auto status = teamd.wait_exit(30000);
  ASSERT_TRUE(status) << describe(teamd);
  EXPECT_EQ(*status, 124) << describe(teamd);
  EXPECT_NE(r.fake_report().find(" halts=1 "), std::string::npos)
      << describe(r.fake.child, "fake-nxt");
}

TEST(Halt, sighup_stops_in_order_with_a_message_and_halts_the_robot) {
  OneRobot r("!!drive");
  ChildProcess teamd(teamd_args({r.mas2j, "--max-time", "30"}));
  ASSERT_TRUE(teamd.wait_for("[doctor] connected Doctor1", 20000)) << describe(teamd);
  teamd.kill(SIGHUP);
  const auto status = teamd.wait_exit(10000);
  ASSERT_TRUE(status) << describe(teamd);
  wait_for_end_of_output(teamd);
  EXPECT_EQ(*status, 129) << describe(teamd);
  EXPECT_NE(teamd.err().find("teamd: SIGHUP received, stopping"), std::string::npos)
      << describe(teamd);
  EXPECT_NE(r.fake_report().find(" halts=1 "), std::string::npos)
      << describe(r.fake.child, "fake-nxt");
}

TEST(StdoutErrors, a_closed_pipe_is_status_1_with_a_message_not_sigpipe) {
  MissionDir dir;
  const std::string asl =
      dir.write("chatty.asl", "!go.\n+!go <- for (.range(I, 1, 200000)) { .print(I) }.\n");
  const auto [status, out] = shell(std::string(TEAMD_BINARY) + " " + asl +
                                   " --max-time 30 | head -1 >/dev/null; exit ${PIPESTATUS[0]}");
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("teamd: cannot write to stdout: Broken pipe; stopping"), std::string::npos)
      << out;
}

TEST(StdoutErrors, dev_full_is_status_1) {
  MissionDir dir;
  const std::string asl = dir.write("hello.asl", "!go.\n+!go <- .print(hello).\n");
  const auto [status, out] =
      shell(std::string(TEAMD_BINARY) + " " + asl + " --max-time 30 >/dev/full");
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("teamd: cannot write to stdout: No space left on device"), std::string::npos)
      << out;
}

TEST(LoadErrors, bad_robot_urls_are_status_2_at_load) {
  MissionDir dir;
  dir.write("a.asl", "!go.\n+!go <- .print(never).\n");
  for (const std::string url :
       {"tcp://nonsense", "tcp://127.0.0.1:99999", "tcp://127.0.0.1:0", "bt://00:16"}) {
    const std::string mas2j =
        dir.write("u.mas2j", "MAS u { agents: a a.asl [nxt=\"" + url + "\"]; }\n");
    ChildProcess teamd(teamd_args({mas2j, "--max-time", "10"}));
    const auto status = teamd.wait_exit(10000);
    ASSERT_TRUE(status) << url << describe(teamd);
    wait_for_end_of_output(teamd);
    EXPECT_EQ(*status, 2) << url << describe(teamd);
    EXPECT_NE(teamd.err().find("agent a: nxt: '" + url + "'"), std::string::npos)
        << describe(teamd);
    EXPECT_EQ(teamd.out().find("never"), std::string::npos) << describe(teamd);
  }
}

TEST(LoadErrors, an_unwritable_svg_and_an_endless_arena_are_status_2) {
  const std::string rescue = std::string(TEAMD_SOURCE_DIR) + "/agents/rescue.mas2j";
  ChildProcess svg(
      teamd_args({rescue, "--fake-nxt", "--svg", "/nonexistent-dir/x.svg", "--max-time", "10"}));
  auto status = svg.wait_exit(10000);
  ASSERT_TRUE(status);
  wait_for_end_of_output(svg);
  EXPECT_EQ(*status, 2) << describe(svg);
  EXPECT_NE(svg.err().find("teamd: --svg: cannot write /nonexistent-dir/x.svg"), std::string::npos)
      << describe(svg);
  ChildProcess arena(
      teamd_args({rescue, "--fake-nxt", "--arena", "/dev/zero", "--max-time", "10"}));
  status = arena.wait_exit(10000);
  ASSERT_TRUE(status);
  wait_for_end_of_output(arena);
  EXPECT_EQ(*status, 2) << describe(arena);
  EXPECT_NE(arena.err().find("arena file /dev/zero is larger than 1048576 bytes"),
            std::string::npos)
      << describe(arena);
}

TEST(LoadErrors, check_reports_a_clone_name_clash_and_an_unknown_infrastructure) {
  MissionDir dir;
  dir.write("ok.asl", "!go.\n+!go <- .print(hi).\n");
  const std::string mas2j = dir.write(
      "c.mas2j", "MAS c {\n  infrastructure: Jade\n  agents: ok #3;\n    ok1 ok.asl;\n}\n");
  ChildProcess check(teamd_args({"check", mas2j}));
  auto status = check.wait_exit(10000);
  ASSERT_TRUE(status);
  wait_for_end_of_output(check);
  EXPECT_EQ(*status, 2) << describe(check);
  EXPECT_NE(
      check.err().find("c.mas2j:4:5: error: agent name ok1 is declared twice (ok #3 makes it"),
      std::string::npos)
      << describe(check);
  EXPECT_NE(check.err().find("warning: infrastructure Jade is not supported"), std::string::npos)
      << describe(check);
  ChildProcess run(teamd_args({mas2j, "--max-time", "10"}));
  status = run.wait_exit(10000);
  ASSERT_TRUE(status);
  wait_for_end_of_output(run);
  EXPECT_EQ(*status, 2) << describe(run);
  EXPECT_NE(run.err().find("c.mas2j:4:5: error: agent name ok1 is declared twice"),
            std::string::npos)
      << describe(run);
}

}  // namespace
}  // namespace teamd::reliability
