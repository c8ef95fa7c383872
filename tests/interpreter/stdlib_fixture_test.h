// Shared by the stdlib_*_test.cpp files: a MAS host that records printed lines, and
// helpers that run a small agent program through the real Agent and standard library.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "agent/agent.h"
#include "stdlib/stdlib.h"
#include "syntax/parse.h"

namespace teamd::testing {

class RecordingHost final : public AgentHost {
 public:
  std::vector<std::string> lines;
  std::vector<std::string> names{"bob", "alice"};

  void output(const Agent&, std::string_view line) override { lines.emplace_back(line); }
  Expected<bool> send(const Message&) override { return Error{"no messages in stdlib tests"}; }
  std::vector<std::string> agent_names() const override { return names; }
  const Clock& clock() const override { return clock_; }
  void after(Agent&, double, std::function<void(Agent&)>) override {}
  void execute_action(Agent&, const Term&, ActionCallback done) override {
    done(ActionOutcome{false, "no environment in stdlib tests", Term()});
  }
  void stop_mas(int) override {}
  Expected<std::string> create_agent(const std::string&, const std::string&,
                                     const Agent&) override {
    return Error{"no agent creation in stdlib tests"};
  }
  bool kill_agent(const std::string&) override { return false; }
  std::uint64_t next_message_number() override { return ++messages_; }

 private:
  Clock clock_;
  std::uint64_t messages_ = 0;
};

inline const IaRegistry& standard_library() {
  static const IaRegistry registry = [] {
    IaRegistry r;
    register_standard_library(r);
    return r;
  }();
  return registry;
}

// Runs the agent program `source` (agent "bob") for at most `budget` cycles; returns the
// lines it printed.
inline std::vector<std::string> lines_printed_by(std::string_view source,
                                                 std::size_t budget = 2000) {
  ParseResult<AgentProgram> parsed = parse_agent_text(source, "test.asl");
  std::string errors;
  for (const Diagnostic& d : parsed.diagnostics)
    if (d.severity == Diagnostic::Severity::error) errors += format_diagnostic(d) + "\n";
  EXPECT_TRUE(parsed.ok()) << errors << source;
  if (!parsed.value) return {};
  RecordingHost host;
  Agent agent("bob", host, standard_library());
  auto loaded = agent.load(*parsed.value, "");
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  agent.run(budget);
  return host.lines;
}

// Runs `body` as the plan of the initial goal !t, after the beliefs `beliefs`. A failure
// of the plan prints "error <error id>: <error_msg>".
inline std::vector<std::string> run_body(std::string_view body, std::string_view beliefs = "") {
  std::string source(beliefs);
  source += "\n!t.\n+!t <- ";
  source += body;
  source += ".\n-!t[error(E), error_msg(M)] <- .print(\"error \", E, \": \", M).\n";
  return lines_printed_by(source);
}

// One table row: a plan body and the lines it must print.
struct Case {
  std::string body;
  std::vector<std::string> expected;
};

// Each row whose printed lines differ from what it expects, with what it printed; empty
// when every row prints its lines (tests assert EXPECT_EQ(mismatched_cases(...), "")).
inline std::string mismatched_cases(const std::vector<Case>& cases, std::string_view beliefs = "") {
  auto joined = [](const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& l : lines) text += "\n    | " + l;
    return text;
  };
  std::string report;
  for (const Case& c : cases) {
    const std::vector<std::string> got = run_body(c.body, beliefs);
    if (got != c.expected)
      report += c.body + "\n  printed:" + joined(got) + "\n  expected:" + joined(c.expected) + "\n";
  }
  return report;
}

}  // namespace teamd::testing
