// A plan's line as Jason's .intention reports it (code_line): the line of its label, else of
// the ':', '<:', '<-' or '.' that follows its trigger; diagnostics keep the plan's start.
#include <gtest/gtest.h>

#include "syntax/parse.h"

namespace teamd {
namespace {

AgentProgram parse_code_lines_ok(std::string_view text) {
  ParseResult<AgentProgram> result = parse_agent_text(text, "agent.asl");
  EXPECT_TRUE(result.ok());
  return result.value ? *result.value : AgentProgram{};
}

TEST(PlanCodeLine, is_the_label_line_else_the_line_after_the_trigger) {
  const AgentProgram program = parse_code_lines_ok(
      "+!g1\n  : true\n  <- a.\n@l2\n+!g2 <- a.\n+!g3\n   <: false\n   <- a.\n+!g4 <- a.\n+!g5\n  "
      ".\n");
  std::vector<std::uint32_t> lines;
  for (const PlanPtr& p : program.plans) lines.push_back(p->code_line);
  EXPECT_EQ(lines, (std::vector<std::uint32_t>{2, 4, 7, 9, 11}));
  EXPECT_EQ(program.plans[0]->pos.line, 1u);  // diagnostics still point at the plan's start
}

}  // namespace
}  // namespace teamd
