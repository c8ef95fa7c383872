// fake-nxt: a simulated LeJOS NXT on a TCP port, for the bridge, the tests and people.
//   fake-nxt --listen tcp://127.0.0.1:PORT --robot rescuer|doctor --name NAME
//            [--profile teamd|legacy] [--arena FILE] [--seed N] [--speed X]
//            [--faults SPEC] [--svg FILE] [--start X,Y,H]
// Prints "listening on tcp://127.0.0.1:PORT" first (port 0 picks one); runs until SIGINT or
// SIGTERM, then writes the SVG.
#include <spdlog/spdlog.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "fake/fake_nxt.h"
#include "protocol/text_fields.h"

namespace {

int usage(const std::string& why) {
  std::cerr << "fake-nxt: " << why << "\n"
            << "usage: fake-nxt --listen tcp://127.0.0.1:PORT --robot rescuer|doctor --name NAME\n"
               "                [--profile teamd|legacy] [--arena FILE] [--seed N] [--speed X]\n"
               "                [--faults SPEC] [--svg FILE] [--start X,Y,H] [--verbose]\n";
  return 2;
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
