// Robots bound to agents, end to end with the real `teamd` binary: in-process fake NXTs
// (--fake-nxt) and `fake-nxt` processes over loopback TCP, both profiles; the agent keeps
// handling messages while its robot acts; a robot killed mid-action; bad robot input; a
// bt:// robot on a machine without Bluetooth; stopping within 2 s. Plus the option parsing.
#include <gtest/gtest.h>
#include <teamd/nxt_environment.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "child_process.h"
#include "environment/robot_binding.h"

#ifndef FAKE_NXT_BINARY
#define FAKE_NXT_BINARY ""
#endif

namespace teamd::nxt {
namespace {

namespace fs = std::filesystem;
using testing::ChildProcess;

const std::string data_dir = std::string(TEAMD_SOURCE_DIR) + "/tests/nxt_bridge/data";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// A scratch folder with the test agents and a rewritten copy of a .mas2j.
class Scratch {
 public:
  Scratch() {
    static std::atomic<int> n{0};
    dir_ = fs::temp_directory_path() /
           ("teamd-binding-" + std::to_string(getpid()) + "-" + std::to_string(n++));
    fs::create_directories(dir_);
    for (const auto& e : fs::directory_iterator(data_dir)) {
      if (e.path().extension() == ".asl") fs::copy_file(e.path(), dir_ / e.path().filename());
    }
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Copies data/NAME with the replacements applied; returns its path.
  std::string mas2j(const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string text = read_text(fs::path(data_dir) / name);
    for (const auto& [from, to] : edits) replace_all(text, from, to);
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path path(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_;
};

// A `fake-nxt` process on an ephemeral loopback port.
struct FakeProcess {
  FakeProcess(const std::string& role, const std::string& name, const std::string& profile,
              const std::string& speed, const std::string& faults = "")
      : child(args(role, name, profile, speed, faults)) {
    auto line = child.line_after("listening on ", 10000);
    if (line) url = *line;
  }
  static std::vector<std::string> args(const std::string& role, const std::string& name,
                                       const std::string& profile, const std::string& speed,
                                       const std::string& faults) {
    std::vector<std::string> a = {FAKE_NXT_BINARY,
                                  "--listen",
                                  "tcp://127.0.0.1:0",
                                  "--robot",
                                  role,
                                  "--name",
                                  name,
                                  "--profile",
                                  profile,
                                  "--speed",
                                  speed,
                                  "--seed",
                                  "5",
                                  "--verbose"};
    if (!faults.empty()) {
      a.push_back("--faults");
      a.push_back(faults);
    }
    return a;
  }
  ChildProcess child;
  std::string url;
};

std::vector<std::string> teamd(std::vector<std::string> args) {
  args.insert(args.begin(), TEAMD_BINARY);
  return args;
}

std::string describe(const ChildProcess& p) {
  return "--- stdout ---\n" + p.out() + "\n--- stderr ---\n" + p.err();
}

// What every successful run of bind.mas2j prints, whatever the robots and the profile.
void expect_mission(const ChildProcess& p, bool legacy) {
  const std::string out = p.out();
  for (const char* line :
       {"[doctor] connected Doctor1", "[rescuer] connected Rescuer", "[doctor] goto start",
        "[doctor] goto done", "[doctor] attend done", "[doctor] beep done",
        "[rescuer] search start", "[rescuer] found 1 ", "[rescuer] removed 1",
        "[rescuer] search ended", "[rescuer] search action done", "[rescuer] doctor done",
        "[rescuer] all done"}) {
    EXPECT_NE(out.find(line), std::string::npos) << "missing '" << line << "'\n" << describe(p);
  }
  // An unknown action fails with a clear reason.
  EXPECT_NE(
      out.find("[doctor] fly failed: robot Doctor1 has no action fly/1 (robot actions: goto/2"),
      std::string::npos)
      << describe(p);
  // The doctor answered pings while its goto ran.
  const std::size_t start = out.find("[doctor] goto start"), done = out.find("[doctor] goto done");
  ASSERT_NE(start, std::string::npos);
  ASSERT_NE(done, std::string::npos);
  EXPECT_NE(out.substr(start, done - start).find("[doctor] pong "), std::string::npos)
      << "no pong while the robot drove\n"
      << describe(p);
  // Colours are atoms: found(K, X, Y, red).
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\[rescuer\] found \d+ (red|navy|green) at )")))
      << describe(p);
  if (legacy) {
    EXPECT_NE(p.err().find("(legacy robot): beep is not in the 2012 protocol"), std::string::npos)
        << describe(p);
    EXPECT_EQ(out.find("[doctor] pose seen"), std::string::npos) << "legacy robots report no pose";
  } else {
    EXPECT_NE(out.find("[doctor] pose seen"), std::string::npos) << describe(p);
  }
}

// --- option parsing ----------------------------------------------------------------------

AgentDecl decl(const std::string& name, std::map<std::string, Term> options) {
  AgentDecl d;
  d.name = name;
  d.source_file = name + ".asl";
  d.options = std::move(options);
  return d;
}

TEST(Binding, OptionsAreReadAndDefaulted) {
  MasProject p;
  p.agents.push_back(decl("rescuer", {{"nxt", Term::string("bt://00:16:53:12:AD:91")},
                                      {"nxt_name", Term::string("Rescuer")}}));
  p.agents.push_back(decl("medic", {{"nxt", Term::string("tcp://127.0.0.1:7002")},
                                    {"nxt_profile", Term::string("legacy")},
                                    {"nxt_role", Term::string("doctor")},
                                    {"nxt_retry", Term::number(3)},
                                    {"nxt_give_up", Term::string("continue")}}));
  p.agents.push_back(decl("operator", {}));
  auto b = bindings_from_project(p);
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_EQ(b->size(), 2u);
  EXPECT_EQ((*b)[0].agent, "rescuer");
  EXPECT_EQ((*b)[0].name, "Rescuer");
  EXPECT_EQ((*b)[0].profile, ProfileKind::teamd);
  EXPECT_EQ((*b)[0].retry, 0u);
  EXPECT_TRUE((*b)[0].exit_on_give_up);
  EXPECT_EQ(binding_role((*b)[0]), RobotRole::rescuer);  // inferred from the name
  EXPECT_EQ((*b)[1].name, "medic");
  EXPECT_EQ((*b)[1].profile, ProfileKind::legacy);
  EXPECT_EQ((*b)[1].retry, 3u);
  EXPECT_FALSE((*b)[1].exit_on_give_up);
  EXPECT_EQ(binding_role((*b)[1]), RobotRole::doctor);
}

TEST(Binding, BadOptionsNameTheAgent) {
  const std::vector<std::pair<std::map<std::string, Term>, std::string>> cases = {
      {{{"nxt", Term::string("usb://x")}}, "agent a: nxt must be"},
      {{{"nxt", Term::string("mem://A")}, {"nxt_profile", Term::string("lejos")}},
       "nxt_profile must be"},
      {{{"nxt", Term::string("mem://A")}, {"nxt_role", Term::string("medic")}}, "nxt_role must be"},
      {{{"nxt", Term::string("mem://A")}, {"nxt_retry", Term::string("often")}},
       "nxt_retry must be"},
      {{{"nxt", Term::string("mem://A")}, {"nxt_give_up", Term::string("panic")}},
       "nxt_give_up must be"},
  };
  for (const auto& [options, want] : cases) {
    MasProject p;
    p.agents.push_back(decl("a", options));
    auto b = bindings_from_project(p);
    ASSERT_FALSE(b.ok()) << want;
    EXPECT_NE(b.error().message.find(want), std::string::npos) << b.error().message;
  }
  MasProject twice;
  twice.agents.push_back(
      decl("a", {{"nxt", Term::string("mem://A")}, {"nxt_name", Term::string("R")}}));
  twice.agents.push_back(
      decl("b", {{"nxt", Term::string("mem://B")}, {"nxt_name", Term::string("R")}}));
  EXPECT_FALSE(bindings_from_project(twice).ok());
  MasProject numbered;
  numbered.agents.push_back(decl("d", {{"nxt", Term::string("mem://A")}}));
  numbered.agents.back().numbered = true;
  numbered.agents.back().instances = 2;
  EXPECT_FALSE(bindings_from_project(numbered).ok());
}

TEST(Binding, ColoursAreAtoms) {
  EXPECT_EQ(colour_atom_name("Red"), "red");
  EXPECT_EQ(colour_atom_name("Light gray"), "light_gray");
  EXPECT_EQ(colour_atom_name("Dark Gray"), "dark_gray");
  EXPECT_EQ(lejos_colour_name("navy"), "Navy");
  EXPECT_EQ(lejos_colour_name("light_gray"), "Light gray");
  EXPECT_EQ(lejos_colour_name("dark_gray"), "Dark Gray");
  EXPECT_EQ(lejos_colour_name("mauve"), "Mauve");
}

// --- end to end --------------------------------------------------------------------------

class BindingE2E : public ::testing::TestWithParam<std::string> {};

TEST_P(BindingE2E, InProcessFakeNxts) {
  const std::string profile = GetParam();
  Scratch s;
  const std::string mas =
      s.mas2j("bind.mas2j", {{"nxt_profile=\"teamd\"", "nxt_profile=\"" + profile + "\""}});
  const std::string svg = s.path("run.svg").string();
  ChildProcess p(
      teamd({mas, "--fake-nxt", "--speed", "10", "--seed", "3", "--svg", svg, "--max-time", "90"}));
  auto status = p.wait_exit(100000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 0) << describe(p);
  expect_mission(p, profile == "legacy");
  const std::string picture = read_text(svg);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("<title>Doctor1</title>"), std::string::npos);
  EXPECT_NE(picture.find("<title>Rescuer</title>"), std::string::npos);
  EXPECT_NE(picture.find("(removed)"), std::string::npos) << "the operator removed sheets";
}

TEST_P(BindingE2E, FakeNxtProcessesOverTcp) {
  if (std::string(FAKE_NXT_BINARY).empty()) GTEST_SKIP() << "no fake-nxt binary";
  const std::string profile = GetParam();
  FakeProcess doctor("doctor", "Doctor1", profile, "10");
  FakeProcess rescuer("rescuer", "Rescuer", profile, "10");
  ASSERT_FALSE(doctor.url.empty()) << doctor.child.err();
  ASSERT_FALSE(rescuer.url.empty()) << rescuer.child.err();
  Scratch s;
  const std::string mas =
      s.mas2j("bind.mas2j", {{"nxt_profile=\"teamd\"", "nxt_profile=\"" + profile + "\""},
                             {"tcp://127.0.0.1:7002", doctor.url},
                             {"tcp://127.0.0.1:7001", rescuer.url}});
  ChildProcess p(teamd({mas, "--speed", "10", "--max-time", "90"}));
  auto status = p.wait_exit(100000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 0) << describe(p);
  expect_mission(p, profile == "legacy");
  // teamd closed politely: the fakes saw the PC's end of stream (00 00).
  EXPECT_TRUE(doctor.child.wait_for_any("end of stream from the PC", 3000)) << doctor.child.err();
  EXPECT_TRUE(rescuer.child.wait_for_any("end of stream from the PC", 3000)) << rescuer.child.err();
}

INSTANTIATE_TEST_SUITE_P(Profiles, BindingE2E, ::testing::Values("teamd", "legacy"));

TEST(BindingFaults, RobotKilledMidActionFailsTheActionAndTheMasGoesOn) {
  if (std::string(FAKE_NXT_BINARY).empty()) GTEST_SKIP() << "no fake-nxt binary";
  auto doctor = std::make_unique<FakeProcess>("doctor", "Doctor1", "teamd", "4");
  ASSERT_FALSE(doctor->url.empty());
  Scratch s;
  const std::string mas = s.mas2j("kill.mas2j", {{"tcp://127.0.0.1:7002", doctor->url}});
  ChildProcess p(teamd({mas, "--speed", "4", "--max-time", "60"}));
  ASSERT_TRUE(p.wait_for("[doctor] connected Doctor1", 20000)) << describe(p);
  ASSERT_TRUE(p.wait_for("[doctor] goto start", 20000)) << describe(p);
  ASSERT_TRUE(p.wait_for("[doctor] pong ", 20000)) << describe(p);
  doctor->child.kill(SIGKILL);
  doctor.reset();
  auto status = p.wait_exit(60000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 0) << describe(p);
  const std::string out = p.out();
  EXPECT_NE(out.find("[doctor] disconnected Doctor1: "), std::string::npos) << describe(p);
  const std::size_t failed = out.find("[doctor] visit failed: robot Doctor1");
  ASSERT_NE(failed, std::string::npos) << describe(p);
  EXPECT_NE(out.find("unreachable", failed), std::string::npos) << describe(p);
  EXPECT_EQ(out.find("[doctor] goto done"), std::string::npos);
  // The MAS went on: the doctor kept answering pings after its robot was gone.
  EXPECT_NE(out.find("[doctor] pong ", failed), std::string::npos) << describe(p);
  EXPECT_NE(out.find("[doctor] stopping after the failure"), std::string::npos) << describe(p);
  EXPECT_NE(p.err().find("gave up after 2 connection attempts"), std::string::npos) << describe(p);
}

TEST(BindingFaults, BadRobotInputIsLoggedWithNameAndHexAndTheLinkReset) {
  if (std::string(FAKE_NXT_BINARY).empty()) GTEST_SKIP() << "no fake-nxt binary";
  FakeProcess doctor("doctor", "Doctor1", "teamd", "10", "unknown_at=6");
  FakeProcess rescuer("rescuer", "Rescuer", "teamd", "10", "garbage_at=8");
  ASSERT_FALSE(doctor.url.empty());
  ASSERT_FALSE(rescuer.url.empty());
  Scratch s;
  const std::string mas = s.mas2j(
      "bind.mas2j", {{"tcp://127.0.0.1:7002", doctor.url}, {"tcp://127.0.0.1:7001", rescuer.url}});
  ChildProcess p(teamd({mas, "--speed", "10", "--max-time", "90"}));
  auto status = p.wait_exit(100000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 0) << describe(p);
  const std::string err = p.err();
  EXPECT_NE(err.find("nxt Doctor1: bad input from the robot"), std::string::npos) << describe(p);
  EXPECT_NE(err.find("[bytes: 46 4C 59 20 31]; resetting the link"), std::string::npos)
      << describe(p);
  EXPECT_NE(err.find("nxt Rescuer: bad input from the robot"), std::string::npos) << describe(p);
  EXPECT_TRUE(std::regex_search(
      err, std::regex(R"(nxt Rescuer: bad input from the robot .*\[bytes: [0-9A-F ]*FF)")))
      << describe(p);
  // Reconnected and finished the mission: the reset link did not stop the MAS.
  EXPECT_NE(p.out().find("[doctor] disconnected Doctor1: bad input"), std::string::npos)
      << describe(p);
  expect_mission(p, false);
}

TEST(BindingBluetooth, NoBluetoothNamesTheRobotAndTheCauseThenExits) {
  Scratch s;
  const std::string mas = s.mas2j("bluetooth.mas2j", {});
  ChildProcess p(teamd({mas, "--speed", "10", "--max-time", "60"}));
  auto status = p.wait_exit(65000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 3) << describe(p);
  const std::string err = p.err();
  EXPECT_NE(
      err.find("teamd: agent rescuer: cannot reach robot Rescuer at bt://00:16:53:12:AD:91: "),
      std::string::npos)
      << describe(p);
  EXPECT_NE(err.find("gave up after 2 connection attempts"), std::string::npos) << describe(p);
  EXPECT_NE(err.find("stopping the MAS"), std::string::npos) << describe(p);
  if (err.find("Bluetooth is not available") == std::string::npos) {
    std::printf("note: this machine has Bluetooth; the attempts failed for another reason\n");
  }
}

TEST(BindingBluetooth, RetryForeverKeepsTryingUntilStopped) {
  Scratch s;
  const std::string mas = s.mas2j("bluetooth.mas2j", {{"nxt_retry=2", "nxt_retry=\"forever\""}});
  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess p(teamd({mas, "--max-time", "2"}));
  auto status = p.wait_exit(10000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 124) << describe(p);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(4500))
      << "stop took too long";
  EXPECT_NE(p.err().find("retrying with backoff (nxt_retry=forever)"), std::string::npos)
      << describe(p);
  EXPECT_EQ(p.err().find("gave up"), std::string::npos) << describe(p);
}

TEST(BindingStop, SigtermClosesRobotLinksPolitelyWithinTwoSeconds) {
  if (std::string(FAKE_NXT_BINARY).empty()) GTEST_SKIP() << "no fake-nxt binary";
  FakeProcess doctor("doctor", "Doctor1", "teamd", "1");
  FakeProcess rescuer("rescuer", "Rescuer", "teamd", "1");
  ASSERT_FALSE(doctor.url.empty());
  ASSERT_FALSE(rescuer.url.empty());
  Scratch s;
  const std::string mas = s.mas2j(
      "bind.mas2j", {{"tcp://127.0.0.1:7002", doctor.url}, {"tcp://127.0.0.1:7001", rescuer.url}});
  ChildProcess p(teamd({mas, "--max-time", "60"}));
  ASSERT_TRUE(p.wait_for("[doctor] goto start", 20000)) << describe(p);
  ASSERT_TRUE(p.wait_for("[rescuer] connected Rescuer", 20000)) << describe(p);
  ASSERT_TRUE(p.wait_for("[doctor] connected Doctor1", 20000)) << describe(p);
  const auto t0 = std::chrono::steady_clock::now();
  p.kill(SIGTERM);
  auto status = p.wait_exit(5000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 143) << describe(p);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(2000)) << describe(p);
  EXPECT_TRUE(doctor.child.wait_for_any("end of stream from the PC", 3000)) << doctor.child.err();
  EXPECT_TRUE(rescuer.child.wait_for_any("end of stream from the PC", 3000)) << rescuer.child.err();
}

TEST(BindingStop, InProcessFakesStopWithinTwoSeconds) {
  Scratch s;
  const std::string mas = s.mas2j("bind.mas2j", {});
  ChildProcess p(teamd({mas, "--fake-nxt", "--max-time", "60"}));
  ASSERT_TRUE(p.wait_for("[doctor] connected Doctor1", 20000)) << describe(p);
  const auto t0 = std::chrono::steady_clock::now();
  p.kill(SIGINT);
  auto status = p.wait_exit(5000);
  ASSERT_TRUE(status) << describe(p);
  EXPECT_EQ(*status, 130) << describe(p);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(2000)) << describe(p);
}

}  // namespace
}  // namespace teamd::nxt
