// Scenario tests of a whole project: the project's agents run beside the test agent, and a
// project agent's .stopMAS becomes the test agent's percept mas_stopped(Agent, Status).
#include "cli/test_scenario.h"

#include <filesystem>

#include "agent/agent.h"
#include "cli/environments.h"
#include "mas/runtime.h"
#include "syntax/diagnostics.h"
#include "syntax/parse.h"

namespace teamd {

std::string prepare_scenario(Runtime& runtime, const std::string& test_file,
                             const ScenarioOptions& options, MasProject& project) {
  namespace fs = std::filesystem;
  fs::path file(options.mas2j);
  if (file.is_relative()) file = fs::path(test_file).parent_path() / file;
  auto parsed = parse_mas2j_file(file.lexically_normal().string());
  if (!parsed.ok()) {
    for (const Diagnostic& d : parsed.diagnostics)
      if (d.severity == Diagnostic::Severity::error) {
        const std::string text = format_diagnostic(d);
        return "mas2j: " + text.substr(0, text.find('\n'));
      }
    return "mas2j: " + file.string() + " does not load";
  }
  project = *parsed.value;
  EnvironmentOptions environments;
  environments.fake_nxt = options.fake_nxt;
  if (!install_environments(runtime, project, environments))
    return "mas2j: the project's robots cannot be bound";
  return {};
}

void report_stop_mas_to(Runtime& runtime, const std::string& test_agent) {
  runtime.internal_actions().add(".stopMAS", [&runtime, test_agent](IaCall& call) {
    int exit_code = 0;
    double deadline = 0;
    if (call.arity() >= 1 && call.arg(0).is_number())
      deadline = static_cast<int>(call.arg(0).number_value());
    if (call.arity() >= 2 && call.arg(1).is_number())
      exit_code = static_cast<int>(call.arg(1).number_value());
    if (call.agent().name() == test_agent) {
      call.agent().stop_mas_after(exit_code, deadline);
      return IaResult::success();
    }
    const Term stopped = Term::structure(
        intern("mas_stopped"), {Term::atom(call.agent().name()), Term::number(exit_code)});
    runtime.schedule_at(runtime.clock().now_ms() + deadline, [&runtime, test_agent, stopped] {
      runtime.add_percept(test_agent, stopped);
    });
    return IaResult::success();
  });
}

}  // namespace teamd
