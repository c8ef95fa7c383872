// fake-nxt: a simulated LeJOS NXT on a TCP port, for the bridge, the tests and people.
//   fake-nxt --listen tcp://127.0.0.1:PORT --robot rescuer|doctor --name NAME
//            [--profile teamd|legacy] [--arena FILE] [--seed N] [--speed X]
//            [--faults SPEC] [--svg FILE] [--start X,Y,H] [--boot N] [--verbose]
//   fake-nxt --help | --version          (the command line on CLI11)
// Prints "listening on tcp://127.0.0.1:PORT" first (port 0 picks one); runs until SIGINT or
// SIGTERM, then writes the SVG and prints one report line (what the robot did and what the
// faults did: "fake-nxt NAME report: ..."), which the soak test checks.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fake/fake_nxt.h"
#include "protocol/text_fields.h"

namespace {

// Bad usage, in teamd's style: `fake-nxt: WHY`, where the usage is, status 2.
int usage(const std::string& why) {
  std::cerr << "fake-nxt: " << why << "\n(fake-nxt --help gives the usage)\n";
  return 2;
}

std::string keys(const std::vector<int>& ks) {
  std::string out = "[";
  for (std::size_t i = 0; i < ks.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(
        ks[i]);  // not `"," + to_string()`: gcc 12's -Wrestrict false positive in Release
  }
  return out + "]";
}

// One line, key=value, for people and for the soak test: commands carried out (each id once,
// or how many twice), messages, connections, what the faults did, sheets reported/removed.
std::string report_line(const teamd::nxt::FakeNxt& fake) {
  const auto s = fake.snapshot();
  std::size_t twice = 0;
  for (const auto& [id, n] : s.executions) twice += n > 1 ? 1 : 0;
  std::ostringstream out;
  out << "fake-nxt " << fake.name() << " report: commands=" << s.executions.size()
      << " executed_twice=" << twice << " messages_sent=" << s.messages_sent
      << " messages_received=" << s.messages_received << " connections=" << s.connections
      << " fault_drops=" << s.links_dropped_by_faults << " corrupted_frames=" << s.frames_corrupted
      << " reports_repeated=" << s.reports_repeated << " halts=" << s.halts
      << " reported=" << keys(s.reported_keys) << " removed=" << keys(s.removed_keys);
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace teamd::nxt;
  std::string listen, svg_path, robot, profile, arena, seed, speed_text, faults, boot, start;
  FakeOptions options;
  bool verbose = false;
  CLI::App app(
      "fake-nxt simulates a LEGO NXT running teamd's LeJOS robot program (a rescuer or a doctor on "
      "a table of "
      "coloured sheets) on a TCP port, for teamd's NXT bridge, its tests and people.",
      "fake-nxt");
  app.set_version_flag("--version", std::string("fake-nxt (teamd) ") + TEAMD_VERSION);
  app.footer(
      "Prints `listening on tcp://IP:PORT` first (port 0 picks one) and runs until SIGINT or "
      "SIGTERM; then writes "
      "the SVG and prints one line, `fake-nxt NAME report: ...`, of what the robot did and what "
      "the faults did.");
  app.get_formatter()->column_width(26);
  app.add_option("--listen", listen, "where to listen: tcp://IP:PORT")
      ->type_name("URL")
      ->required();
  app.add_option("--robot", robot, "the robot's program: rescuer or doctor")
      ->type_name("ROLE")
      ->required();
  app.add_option("--name", options.name, "the robot's name (the .mas2j's nxt_name)")
      ->type_name("NAME")
      ->required();
  app.add_option("--profile", profile,
                 "the wire and strings: teamd (default) or legacy (the 2012 system's)")
      ->type_name("PROFILE");
  app.add_option("--arena", arena, "the table (default: the rescue arena)")->type_name("FILE");
  app.add_option("--seed", seed, "the world's and the faults' random seed")->type_name("N");
  app.add_option("--speed", speed_text, "time runs X times faster than real time")->type_name("X");
  app.add_option("--faults", faults,
                 "link and robot faults, e.g. drop_prob=0.01,split=7 (docs/robots.md)")
      ->type_name("SPEC");
  app.add_option("--svg", svg_path, "write the table with the robot's track here at the end")
      ->type_name("FILE");
  app.add_option(
         "--start", start,
         "the robot's start pose: x and y in cm, the heading in degrees (0: +x, counter-clockwise)")
      ->type_name("X,Y,H");
  app.add_option("--boot", boot,
                 "the boot number the robot reports (default: a new one per process)")
      ->type_name("N");
  app.add_flag("--verbose", verbose, "debug log on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return usage(e.what());
  }
  if (verbose) spdlog::set_level(spdlog::level::debug);
  double speed = 1;
  if (auto role = parse_role(robot)) {
    options.role = *role;
  } else {
    return usage("--robot must be rescuer or doctor");
  }
  if (!profile.empty()) {
    auto p = parse_profile(profile);
    if (!p) return usage("--profile must be teamd or legacy");
    options.profile = *p;
  }
  if (!arena.empty()) {
    auto loaded = load_arena(arena);
    if (!loaded) return usage(loaded.error().message);
    options.arena = *loaded;
  }
  if (!seed.empty()) {
    auto n = parse_unsigned(seed, ~0ull);
    if (!n) return usage("--seed must be a number");
    options.seed = *n;
  }
  if (!speed_text.empty()) {
    auto s = parse_decimal(speed_text);
    if (!s || *s <= 0) return usage("--speed must be a positive number");
    speed = *s;
  }
  if (!faults.empty()) {
    auto f = parse_fault_plan(faults);
    if (!f) return usage(f.error().message);
    options.faults = *f;
  }
  if (!boot.empty()) {
    auto n = parse_unsigned(boot, 0xFFFFFFFFull);
    if (!n) return usage("--boot must be a number");
    options.boot = static_cast<std::uint32_t>(*n);
  }
  if (!start.empty()) {
    double x, y, h;
    if (std::sscanf(start.c_str(), "%lf,%lf,%lf", &x, &y, &h) != 3)
      return usage("--start takes X,Y,H");
    options.start = RobotPose{x, y, h};
  }
  if (!listen.starts_with("tcp://")) return usage("--listen takes tcp://IP:PORT");

  if (!options.boot) {
    // A restarted program is a new boot (the bridge then fails what the old one had
    // acknowledged), so the default is not from the seed: same seed, same run, new boot.
    const auto now = std::chrono::system_clock::now().time_since_epoch().count();
    options.boot = static_cast<std::uint32_t>(
        (static_cast<std::uint64_t>(now) ^ (getpid() * 2654435761u)) % 1000000000u + 1);
  }

  boost::asio::io_context io;
  teamd::Clock clock(speed);
  FakeNxt fake(io, clock, options);
  auto url = fake.listen(listen);
  if (!url) {
    std::cerr << "fake-nxt: " << url.error().message << "\n";
    return 1;
  }
  std::cout << "listening on " << *url << std::endl;  // first line: tests read the port here
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) {
    fake.stop();
    io.stop();
  });
  io.run();
  std::cout << report_line(fake) << std::endl;
  if (!svg_path.empty()) {
    std::ofstream out(svg_path);
    out << fake.svg();
    if (!out) {
      std::cerr << "fake-nxt: cannot write " << svg_path << "\n";
      return 1;
    }
  }
  return 0;
}
