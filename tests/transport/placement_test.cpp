// Placement with Jason's syntax (`at "host"` on agents and on the environment): the hosts a
// project names, which agents a host runs, and the MQTT infrastructure accepted.
#include <gtest/gtest.h>

#include "mas/project_check.h"
#include "syntax/mas2j_options.h"
#include "syntax/parse.h"

namespace teamd {
namespace {

MasProject parsed(const std::string& text) {
  auto p = parse_mas2j_text(text, "t.mas2j");
  EXPECT_TRUE(p.value.has_value());  // the sources are missing: diagnostics, not parse errors
  return p.value ? *p.value : MasProject{};
}

std::vector<std::string> names(const MasProject& p) {
  std::vector<std::string> out;
  for (const AgentDecl& d : p.agents) out.push_back(d.name);
  return out;
}

const char* kProject =
    "MAS rescue {\n"
    "  infrastructure: MQTT(broker(\"mqtt://127.0.0.1:1883\"))\n"
    "  environment: Arena at \"base\"\n"
    "  agents:\n"
    "    operator;\n"
    "    doctor1 doctor.asl [verbose=1] at \"pi1\";\n"
    "    rescuer at \"base\";\n"
    "    doctor2 doctor.asl at \"pi2\";\n"
    "}\n";

TEST(Placement, TheHostsInTheOrderTheyAreNamed) {
  const MasProject p = parsed(kProject);
  EXPECT_EQ(syntax::project_hosts(p), (std::vector<std::string>{"pi1", "base", "pi2"}));
}

TEST(Placement, AgentsWithoutAtRunOnTheHostNamedFirst) {
  const MasProject p = parsed(kProject);
  EXPECT_EQ(names(syntax::part_on_host(p, "pi1", "pi1")),
            (std::vector<std::string>{"operator", "doctor1"}));
  EXPECT_EQ(names(syntax::part_on_host(p, "pi2", "pi1")), (std::vector<std::string>{"doctor2"}));
  EXPECT_EQ(names(syntax::part_on_host(p, "laptop", "pi1")), (std::vector<std::string>{}));
}

TEST(Placement, TheEnvironmentRunsOnItsHostOnly) {
  const MasProject p = parsed(kProject);
  EXPECT_EQ(syntax::environment_host(p), "base");
  EXPECT_FALSE(syntax::part_on_host(p, "base", "pi1").environment.is_nil());
  EXPECT_TRUE(syntax::part_on_host(p, "pi1", "pi1").environment.is_nil());
}

TEST(Placement, TheMqttInfrastructureIsNoWarning) {
  MasProject p = parsed(kProject);
  for (const Diagnostic& d : check_project(p, 1000))
    EXPECT_EQ(d.message.find("infrastructure"), std::string::npos) << d.message;
  p = parsed("MAS x { infrastructure: Jade agents: a; }\n");
  bool warned = false;
  for (const Diagnostic& d : check_project(p, 1000))
    warned = warned || d.message.find("infrastructure Jade") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace teamd
