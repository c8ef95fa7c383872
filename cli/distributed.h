// `teamd --host H [--broker URL] project.mas2j`: this host's part of a MAS spread over
// several hosts through an MQTT broker (docs/distributed.md). The options, and the set-up
// between loading and running.
#pragma once

#include <teamd/transport.h>

#include <memory>
#include <string>
#include <vector>

#include "program/mas_project.h"

namespace teamd {

class Runtime;

struct DistributedOptions {
  std::string host;           // --host: which host this process is (default: the first named)
  std::string broker;         // --broker URL, over the project's MQTT(broker("..."))
  std::string username;       // --mqtt-user (default: the host's name, when a password is given)
  std::string password_file;  // --mqtt-password-file (or $TEAMD_MQTT_PASSWORD)
  std::string cafile;         // --mqtt-cafile: TLS with this CA
};

// What this process runs of a distributed project.
struct HostPlan {
  std::string host;
  std::vector<std::string> hosts;  // every host named
  MasProject part;                 // this host's agents (and environment)
  std::unique_ptr<Transport> transport;
};

// Whether `project` runs on several hosts: infrastructure MQTT(...), --broker or --host.
bool is_distributed(const MasProject& project, const DistributedOptions& options);
// This host's plan and its (not yet started) MQTT transport; an error names what is wrong.
Expected<HostPlan> plan_host(const MasProject& project, const DistributedOptions& options);
// Joins the MAS and waits (up to `max_wait_s`, 0: for ever) until every host is up.
Expected<bool> join_hosts(Runtime& runtime, HostPlan& plan, double max_wait_s);

}  // namespace teamd
