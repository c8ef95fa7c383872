// `teamd --inspect [[HOST:]PORT] [--inspect-token T] [--inspect-control]`.
#include "cli/inspect.h"

#include <teamd/nxt_environment.h>

#include <cstdio>

namespace teamd {

std::unique_ptr<inspector::InspectorServer> start_inspector(Runtime& runtime,
                                                            const RunOptions& options,
                                                            const nxt::NxtEnvironment* robots,
                                                            bool& failed) {
  failed = false;
  if (!options.inspect) return nullptr;
  inspector::InspectorOptions base;
  base.token = options.inspect_token;
  base.control = options.inspect_control;
  auto parsed = inspector::parse_inspect_address(*options.inspect, base);
  if (!parsed) {
    std::fprintf(stderr, "teamd: %s\n", parsed.error().message.c_str());
    failed = true;
    return nullptr;
  }
  inspector::InspectorServer::RobotSource source;
  if (robots) source = [robots] { return robots->status(); };
  auto server = std::make_unique<inspector::InspectorServer>(runtime, *parsed, std::move(source));
  if (auto started = server->start(); !started) {
    std::fprintf(stderr, "teamd: %s\n", started.error().message.c_str());
    failed = true;
    return nullptr;
  }
  std::fprintf(stderr, "teamd: inspector on %s\n", server->url().c_str());
  return server;
}

}  // namespace teamd
