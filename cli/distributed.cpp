// The set-up of one host of a distributed MAS (cli/distributed.h): placement from the
// project's `at "host"`s, the broker and credentials from MQTT(...) and the options.
#include "cli/distributed.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "mas/remote_agents.h"
#include "mas/runtime.h"
#ifdef TEAMD_HAVE_MQTT
#include "mqtt_transport.h"
#endif
#include "syntax/mas2j_options.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

bool is_mqtt(const Term& infrastructure) {
  return infrastructure.is_structure() || infrastructure.is_atom()
             ? std::string(atom_name(infrastructure.functor())) == "MQTT"
             : false;
}

// MQTT(broker("mqtt://..."), cafile("..."), certfile("..."), keyfile("..."), username("..."),
// password_file("...")): the string argument of each.
[[maybe_unused]] std::string infrastructure_setting(const Term& infrastructure,
                                                    const std::string& key) {
  if (!infrastructure.is_structure()) return "";
  for (const Term& arg : infrastructure.args())
    if (arg.is_structure() && std::string(atom_name(arg.functor())) == key && arg.arity() == 1)
      return arg.arg(0).is_string() ? std::string(arg.arg(0).string_value())
                                    : to_string(arg.arg(0));
  return "";
}

[[maybe_unused]] Expected<std::string> read_password(const std::string& file) {
  std::ifstream in(file);
  if (!in) return Error{"cannot read the MQTT password file " + file};
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace

bool is_distributed(const MasProject& project, const DistributedOptions& options) {
  return is_mqtt(project.infrastructure) || !options.broker.empty() || !options.host.empty();
}

Expected<HostPlan> plan_host(const MasProject& project, const DistributedOptions& options) {
  HostPlan plan;
  plan.hosts = syntax::project_hosts(project);
  const std::string default_host = plan.hosts.empty() ? "default" : plan.hosts.front();
  if (plan.hosts.empty()) plan.hosts.push_back(default_host);
  plan.host = options.host.empty() ? default_host : options.host;
  if (std::find(plan.hosts.begin(), plan.hosts.end(), plan.host) == plan.hosts.end())
    std::fprintf(stderr, "teamd: host %s has no agent in %s; it joins the MAS without any\n",
                 plan.host.c_str(), project.file.c_str());
  plan.part = syntax::part_on_host(project, plan.host, default_host);
#ifndef TEAMD_HAVE_MQTT
  return Error{"this teamd was built without MQTT (libmosquitto-dev): it runs one host only"};
#else
  transport::MqttOptions mqtt;
  mqtt.mas = project.name.empty() ? "mas" : project.name;
  mqtt.broker = !options.broker.empty() ? options.broker
                                        : infrastructure_setting(project.infrastructure, "broker");
  if (mqtt.broker.empty()) mqtt.broker = "mqtt://127.0.0.1:1883";
  if (auto address = transport::parse_broker_url(mqtt.broker); !address) return address.error();
  mqtt.cafile = !options.cafile.empty() ? options.cafile
                                        : infrastructure_setting(project.infrastructure, "cafile");
  mqtt.certfile = infrastructure_setting(project.infrastructure, "certfile");
  mqtt.keyfile = infrastructure_setting(project.infrastructure, "keyfile");
  std::string password_file = options.password_file;
  if (password_file.empty())
    password_file = infrastructure_setting(project.infrastructure, "password_file");
  if (!password_file.empty()) {
    auto password = read_password(password_file);
    if (!password) return password.error();
    mqtt.password = *password;
  } else if (const char* env = std::getenv("TEAMD_MQTT_PASSWORD")) {
    mqtt.password = env;
  }
  mqtt.username = !options.username.empty()
                      ? options.username
                      : infrastructure_setting(project.infrastructure, "username");
  if (mqtt.username.empty() && !mqtt.password.empty()) mqtt.username = plan.host;  // the ACL's %u
  plan.transport = transport::make_mqtt_transport(std::move(mqtt));
  return plan;
#endif
}

Expected<bool> join_hosts(Runtime& runtime, HostPlan& plan, double max_wait_s) {
  if (auto attached = runtime.attach_transport(*plan.transport, plan.host); !attached)
    return attached.error();
  std::string others;
  for (const std::string& h : plan.hosts)
    if (h != plan.host) others += (others.empty() ? "" : ", ") + h;
  if (!others.empty() && !runtime.remote_agents()->wait_for_hosts(plan.hosts, 0.5)) {
    std::fprintf(stderr, "teamd: host %s waiting for %s\n", plan.host.c_str(), others.c_str());
    if (!runtime.remote_agents()->wait_for_hosts(plan.hosts, max_wait_s))
      return Error{"host " + plan.host + ": the other hosts (" + others + ") did not come up"};
  }
  return true;
}

}  // namespace teamd
