// Subgoal arguments: distinct unbound variables stay distinct across the goal's event.
#include <gtest/gtest.h>

#include "mas/runtime.h"
#include "syntax/parse.h"

namespace teamd {
namespace {

std::vector<std::string> run_text(const std::string& text) {
  std::vector<std::string> lines;
  RuntimeOptions options;
  options.threads = 1;
  options.output = [&](std::string_view line) { lines.emplace_back(line); };
  Runtime runtime(options);
  auto program = parse_agent_text(text, "main.asl");
  EXPECT_TRUE(program.ok());
  EXPECT_TRUE(runtime.add_agent("main", *program.value));
  EXPECT_EQ(runtime.run(), 0);
  return lines;
}

TEST(GoalArguments, DistinctUnboundVariablesAreNotBoundTogether) {
  auto lines = run_text(
      "!start.\n"
      "+!start <- !q(A, B, C); if (B == C) { .print(A, \" same\") } else { .print(A, \" "
      "distinct\") }.\n"
      "+!q(A, B, C) <- A = 1.\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "[main] 1 distinct");
}

TEST(GoalArguments, AGoalWithTwoUnboundArgumentsFindsItsPlan) {
  auto lines = run_text(
      "!start.\n"
      "+!start <- !p(I, V); .print(I, \" \", V).\n"
      "+!p(x, found(c)).\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "[main] x found(c)");
}

}  // namespace
}  // namespace teamd
