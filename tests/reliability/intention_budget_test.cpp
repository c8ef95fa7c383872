// Issue 14, defect 6, the check-then-act kind of 46e29ac (301 of 300 agents): max_intentions
// was checked only when a `!!g` step queued its event, but the intention is made later,
// when the event is selected. Events queued while the agent was under the limit (behind an
// atomic intention, or achieve messages, which no `!!` step checks) each became one more
// intention: 200 of a limit of 50. The limit is now checked again where the intention is
// made; the event dropped there is reported with the agent, the trigger, the plan and its
// file:line.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "interpreter/stdlib_fixture_test.h"

namespace teamd::reliability {
namespace {

struct IntentionBudgetRun {
  std::size_t most_intentions = 0;
  std::vector<std::string> lines;
  std::string text() const {
    std::string t;
    for (const std::string& l : lines) t += l + "\n";
    return t;
  }
  bool has(std::string_view s) const {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(s) != std::string::npos; });
  }
};

// Runs `source` as agent bob with `settings` and `messages` posted to it, a cycle at a time, noting
// the most intentions it ever had at once.
IntentionBudgetRun run_counting_intentions(std::string_view source, AgentSettings settings,
                                           std::size_t cycles = 5000,
                                           std::vector<Message> messages = {}) {
  IntentionBudgetRun run;
  ParseResult<AgentProgram> parsed = parse_agent_text(source, "budget.asl");
  EXPECT_TRUE(parsed.ok());
  if (!parsed.value) return run;
  testing::RecordingHost host;
  Agent agent("bob", host, testing::standard_library(), settings);
  EXPECT_TRUE(agent.load(*parsed.value, "file:budget.asl").ok());
  for (Message& m : messages) EXPECT_TRUE(agent.post_message(std::move(m)));
  for (std::size_t i = 0; i < cycles && agent.has_work(); ++i) {
    agent.reasoning_cycle();
    run.most_intentions = std::max(run.most_intentions, agent.intentions().size());
  }
  run.lines = host.lines;
  return run;
}

TEST(IntentionBudget, new_focus_goals_queued_behind_an_atomic_intention_stop_at_max_intentions) {
  AgentSettings settings;
  settings.max_intentions = 50;
  // The atomic plan queues 200 `!!w` events while it is the agent's only intention; each
  // check saw 1 intention, and after it all 200 became intentions.
  const auto run = run_counting_intentions(
      "!start.\n"
      "@s[atomic] +!start <- for (.range(I, 1, 200)) { !!w(I) }.\n"
      "+!w(I) <- .wait({+never}).\n",
      settings);
  EXPECT_LE(run.most_intentions, 50u) << run.text();
  EXPECT_GE(run.most_intentions, 49u) << run.text();
  EXPECT_TRUE(run.has("more than 50 intentions (max_intentions)")) << run.text();
  EXPECT_TRUE(run.has("+!w(")) << run.text();
  EXPECT_TRUE(run.has("(budget.asl:3")) << run.text();
}

TEST(IntentionBudget, achieve_messages_stop_at_max_intentions) {
  // Messages make intentions without any `!!` step: only the check where the intention is
  // made bounds them.
  AgentSettings settings;
  settings.max_intentions = 20;
  std::vector<Message> messages;
  for (int i = 0; i < 100; ++i) {
    Message m;
    m.id = "mid" + std::to_string(i);
    m.performative = intern("achieve");
    m.sender = intern("alice");
    m.receiver = intern("bob");
    m.content = Term::structure(intern("w"), {Term::number(i)});
    messages.push_back(std::move(m));
  }
  const auto run =
      run_counting_intentions("+!w(I) <- .wait({+never}).\n", settings, 5000, messages);
  EXPECT_LE(run.most_intentions, 20u) << run.text();
  EXPECT_GE(run.most_intentions, 19u) << run.text();
  EXPECT_TRUE(run.has("more than 20 intentions (max_intentions)")) << run.text();
  EXPECT_TRUE(run.has("(budget.asl:1")) << run.text();
}

}  // namespace
}  // namespace teamd::reliability
