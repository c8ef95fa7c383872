// Test helper: several runtimes in one process as hosts of one MAS, joined by a transport
// (a LocalBus, or MQTT): each host's agents from AgentSpeak text, its output lines kept,
// each run on a thread of its own after every host is up.
#pragma once

#include <gtest/gtest.h>
#include <teamd/transport.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mas/remote_agents.h"
#include "mas/runtime.h"
#include "syntax/parse.h"

namespace teamd::transport_testing {

struct Host {
  Host(std::string name_in, std::unique_ptr<Transport> transport_in, double max_time_s = 20)
      : name(std::move(name_in)), transport(std::move(transport_in)) {
    RuntimeOptions o;
    o.exit_when_idle = false;  // a host waits for the others' messages
    o.max_time_s = max_time_s;
    o.threads = 1;
    o.output = [this](std::string_view line) {
      std::lock_guard lock(mutex);
      lines.emplace_back(line);
    };
    options = o;
  }
  // Before start(): one agent of this host.
  void agent(const std::string& agent_name, const std::string& source) {
    sources.push_back({agent_name, source});
  }
  void start() {
    runtime = std::make_unique<Runtime>(options);
    for (const auto& [agent_name, source] : sources) {
      ParseOptions parse;
      parse.library_paths = options.library_paths;  // include("teamwork.asl") ...
      auto program = parse_agent_text(source, agent_name + ".asl", parse);
      ASSERT_TRUE(program.ok()) << agent_name;
      ASSERT_TRUE(runtime->add_agent(agent_name, *program.value).ok()) << agent_name;
    }
    auto attached = runtime->attach_transport(*transport, name);
    ASSERT_TRUE(attached.ok()) << attached.error().message;
  }
  void run_after(const std::vector<std::string>& hosts) {
    thread = std::thread([this, hosts] {
      if (!runtime->remote_agents()->wait_for_hosts(hosts, 10)) {
        status = -2;
        return;
      }
      status = runtime->run();
      runtime->remote_agents()->stop(status);
    });
  }
  void join() {
    if (thread.joinable()) thread.join();
  }
  std::vector<std::string> output() {
    std::lock_guard lock(mutex);
    return lines;
  }
  bool printed(const std::string& line) {
    auto out = output();
    return std::find(out.begin(), out.end(), line) != out.end();
  }
  std::string dump() {
    std::string text;
    for (const auto& l : output()) text += l + "\n";
    return text;
  }

  std::string name;
  std::unique_ptr<Transport> transport;
  RuntimeOptions options;
  std::vector<std::pair<std::string, std::string>> sources;
  std::unique_ptr<Runtime> runtime;
  std::thread thread;
  int status = -1;
  std::mutex mutex;
  std::vector<std::string> lines;
};

// Starts every host, runs them all, waits for them all.
inline void run_hosts(std::vector<Host*> hosts) {
  std::vector<std::string> names;
  for (Host* h : hosts) names.push_back(h->name);
  for (Host* h : hosts) h->start();
  for (Host* h : hosts) h->run_after(names);
  for (Host* h : hosts) h->join();
}

}  // namespace teamd::transport_testing
