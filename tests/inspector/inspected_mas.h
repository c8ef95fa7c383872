// Test support for the inspector: a Runtime with agents from AgentSpeak text, an Inspection
// attached, run on a thread of its own; polling helpers.
#pragma once

#include <gtest/gtest.h>
#include <teamd/inspection.h>

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mas/runtime.h"
#include "syntax/parse.h"

namespace teamd::testing {

struct InspectedAgentSource {
  std::string name;
  std::string text;
};

class InspectedMas {
 public:
  explicit InspectedMas(const std::vector<InspectedAgentSource>& agents,
                        RuntimeOptions options = {}) {
    options.output = [](std::string_view) {};
    if (options.max_time_s == 0) options.max_time_s = 30;
    runtime = std::make_unique<Runtime>(options);
    for (const auto& source : agents) {
      ParseOptions parse_options;
      parse_options.warn_singletons = false;
      auto program = parse_agent_text(source.text, source.name + ".asl", parse_options);
      if (!program.ok()) {
        ADD_FAILURE() << "cannot parse " << source.name;
        continue;
      }
      auto added = runtime->add_agent(source.name, *program.value, "file:" + source.name + ".asl");
      if (!added) ADD_FAILURE() << added.error().message;
    }
    inspection = std::make_unique<Inspection>(*runtime);
  }
  ~InspectedMas() { finish(); }

  void start() {
    thread = std::thread([this] { exit_code = runtime->run(); });
  }
  int finish(int status = 0) {
    if (thread.joinable()) {
      runtime->stop(status);
      thread.join();
    }
    return exit_code;
  }

  // Takes a mind snapshot and waits for it (at most 5 s).
  std::optional<inspect::MindSnapshot> mind(const std::string& agent,
                                            inspect::MindRequest request = {}) {
    auto promise = std::make_shared<std::promise<inspect::MindSnapshot>>();
    auto future = promise->get_future();
    if (!inspection->request_mind(agent, request, [promise](inspect::MindSnapshot m) {
          promise->set_value(std::move(m));
        }))
      return std::nullopt;
    if (future.wait_for(std::chrono::seconds(5)) != std::future_status::ready) return std::nullopt;
    return future.get();
  }

  std::unique_ptr<Runtime> runtime;
  std::unique_ptr<Inspection> inspection;  // destroyed before the runtime
  std::thread thread;
  int exit_code = -1;
};

// Polls `condition` every 5 ms for at most `seconds`.
inline bool eventually(const std::function<bool()>& condition, double seconds = 5) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

}  // namespace teamd::testing
