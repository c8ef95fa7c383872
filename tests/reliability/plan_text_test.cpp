// Plans sent as text (askHow answers, .relevant_plans) must parse again at the receiver:
// the bugs fuzz_asl and fuzz_message found, as plain tests.
#include "agent/plan_text.h"

#include <gtest/gtest.h>

#include "syntax/parse.h"

namespace teamd {
namespace {

std::string round_trip(const std::string& source) {
  auto plan = parse_plan(source);
  EXPECT_TRUE(plan.ok()) << source;
  if (!plan.ok()) return "";
  const std::string text = plan_to_string(**plan.value);
  auto again = parse_plan(text);
  EXPECT_TRUE(again.ok()) << "printed as: " << text;
  return text;
}

TEST(PlanText, fork_branches_print_as_groups) {
  EXPECT_EQ(round_trip("+!s <- !a |&| (!b; !c); (!d ||| !e) |&| !f."),
            "+!s <- !a |&| (!b; !c); (!d ||| !e) |&| !f.");
}

TEST(PlanText, strings_are_escaped_and_plan_terms_are_braced) {
  EXPECT_EQ(round_trip("+!s <- .print(\"say \\\"hi\\\"\\n\"); .add_plan({+!g <- .print(x)})."),
            "+!s <- .print(\"say \\\"hi\\\"\\n\"); .add_plan({ +!g <- .print(x) }).");
}

}  // namespace
}  // namespace teamd
