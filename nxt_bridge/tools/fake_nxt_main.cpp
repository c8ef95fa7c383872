// fake-nxt: a simulated LeJOS NXT on a TCP port, for the bridge, the tests and people.
//   fake-nxt --listen tcp://127.0.0.1:PORT --robot rescuer|doctor --name NAME
//            [--profile teamd|legacy] [--arena FILE] [--seed N] [--speed X]
//            [--faults SPEC] [--svg FILE] [--start X,Y,H] [--boot N]
// Prints "listening on tcp://127.0.0.1:PORT" first (port 0 picks one); runs until SIGINT or
// SIGTERM, then writes the SVG and prints one report line (what the robot did and what the
// faults did: "fake-nxt NAME report: ..."), which the soak test checks.
#include <spdlog/spdlog.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <iostream>
#include <string>

#include "fake/fake_nxt.h"
#include "protocol/text_fields.h"

namespace {

int usage(const std::string& why) {
  std::cerr << "fake-nxt: " << why << "\n"
            << "usage: fake-nxt --listen tcp://127.0.0.1:PORT --robot rescuer|doctor --name NAME\n"
               "                [--profile teamd|legacy] [--arena FILE] [--seed N] [--speed X]\n"
               "                [--faults SPEC] [--svg FILE] [--start X,Y,H] [--boot N] [--verbose]\n";
  return 2;
}

std::string keys(const std::vector<int>& ks) {
  std::string out = "[";
  for (std::size_t i = 0; i < ks.size(); ++i) out += (i ? "," : "") + std::to_string(ks[i]);
  return out + "]";
}

// One line, key=value, for people and for the soak test: commands carried out (each id once,
// or how many twice), messages, connections, what the faults did, sheets reported/removed.
std::string report_line(const teamd::nxt::FakeNxt& fake) {
  const auto s = fake.snapshot();
  std::size_t twice = 0;
  for (const auto& [id, n] : s.executions) twice += n > 1 ? 1 : 0;
  std::ostringstream out;
  out << "fake-nxt " << fake.name() << " report: commands=" << s.executions.size() << " executed_twice=" << twice
      << " messages_sent=" << s.messages_sent << " messages_received=" << s.messages_received
      << " connections=" << s.connections << " fault_drops=" << s.links_dropped_by_faults
      << " corrupted_frames=" << s.frames_corrupted << " reports_repeated=" << s.reports_repeated << " halts=" << s.halts
      << " reported=" << keys(s.reported_keys) << " removed=" << keys(s.removed_keys);
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace teamd::nxt;
  std::string listen, svg_path;
  FakeOptions options;
  bool have_robot = false, have_name = false;
  double speed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--verbose") {
      spdlog::set_level(spdlog::level::debug);
      continue;
    }
    if (i + 1 >= argc) return usage("missing value after " + arg);
    const std::string value = argv[++i];
    if (arg == "--listen") {
      listen = value;
    } else if (arg == "--robot") {
      auto role = parse_role(value);
      if (!role) return usage("--robot must be rescuer or doctor");
      options.role = *role;
      have_robot = true;
    } else if (arg == "--name") {
      options.name = value;
      have_name = true;
    } else if (arg == "--profile") {
      auto p = parse_profile(value);
      if (!p) return usage("--profile must be teamd or legacy");
      options.profile = *p;
    } else if (arg == "--arena") {
      auto arena = load_arena(value);
      if (!arena) return usage(arena.error().message);
      options.arena = *arena;
    } else if (arg == "--seed") {
      auto seed = parse_unsigned(value, ~0ull);
      if (!seed) return usage("--seed must be a number");
      options.seed = *seed;
    } else if (arg == "--speed") {
      auto s = parse_decimal(value);
      if (!s || *s <= 0) return usage("--speed must be a positive number");
      speed = *s;
    } else if (arg == "--faults") {
      auto f = parse_fault_plan(value);
      if (!f) return usage(f.error().message);
      options.faults = *f;
    } else if (arg == "--svg") {
      svg_path = value;
    } else if (arg == "--boot") {
      auto boot = parse_unsigned(value, 0xFFFFFFFFull);
      if (!boot) return usage("--boot must be a number");
      options.boot = static_cast<std::uint32_t>(*boot);
    } else if (arg == "--start") {
      double x, y, h;
      if (std::sscanf(value.c_str(), "%lf,%lf,%lf", &x, &y, &h) != 3) return usage("--start X,Y,H");
      options.start = RobotPose{x, y, h};
    } else {
      return usage("unknown option " + arg);
    }
  }
  if (listen.empty() || !have_robot || !have_name) return usage("--listen, --robot and --name are required");
  if (!listen.starts_with("tcp://")) return usage("--listen takes tcp://IP:PORT");

  if (!options.boot) {
    // A restarted program is a new boot (the bridge then fails what the old one had
    // acknowledged), so the default is not from the seed: same seed, same run, new boot.
    const auto now = std::chrono::system_clock::now().time_since_epoch().count();
    options.boot = static_cast<std::uint32_t>((static_cast<std::uint64_t>(now) ^ (getpid() * 2654435761u)) % 1000000000u + 1);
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
