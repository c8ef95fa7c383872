// Jason 3's goal conditions (`+!g <: C <- b.`) and sub-plans (`+!g <- b. { plans }`): what
// the parser makes of them, and where a brace after a plan is a directive instead.
#include <gtest/gtest.h>

#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

AgentProgram parse_subplans_ok(std::string_view text) {
  ParseResult<AgentProgram> result = parse_agent_text(text, "agent.asl");
  std::string all;
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Diagnostic::Severity::error) all += format_diagnostic(d) + "\n";
  EXPECT_TRUE(result.ok()) << all;
  return result.value ? *result.value : AgentProgram{};
}

TEST(ParseGoalCondition, is_kept_beside_the_context) {
  const AgentProgram program =
      parse_subplans_ok("+!g(X) : c(X) <: done(X) <- a(X).\n+!h <: false.\n");
  ASSERT_EQ(program.plans.size(), 2u);
  EXPECT_EQ(to_string(program.plans[0]->context), "c(X)");
  EXPECT_EQ(to_string(program.plans[0]->goal_condition), "done(X)");
  EXPECT_EQ(to_string(program.plans[1]->goal_condition), "false");
  EXPECT_TRUE(program.plans[1]->body->empty());
}

TEST(ParseGoalCondition, a_plan_without_one_has_nil) {
  const AgentProgram program = parse_subplans_ok("+!g <- a.\n");
  EXPECT_TRUE(program.plans.at(0)->goal_condition.is_nil());
}

TEST(ParseSubPlans, follow_the_plan_and_share_its_variables) {
  const AgentProgram program = parse_subplans_ok(
      "+!cnp(Id, Task) <- !call(LP). {\n"
      "  +!call(LP) <- .print(Id, LP).\n"
      "  +!bids(LP) : NP = 2 <: false <- .wait(10). {\n"
      "     +propose(Id, _) : NP > 1 <- .done.\n"
      "  }\n"
      "}\n"
      "+!other <- b.\n");
  ASSERT_EQ(program.plans.size(), 2u);
  const Plan& cnp = *program.plans[0];
  EXPECT_EQ(cnp.var_count, 3u);  // Id, Task, LP
  ASSERT_EQ(cnp.subplans.size(), 2u);
  const Plan& call = *cnp.subplans[0];
  // LP and Id are the enclosing plan's variables 2 and 0.
  EXPECT_EQ(call.trigger.literal.arg(0).var_index(), 2u);
  EXPECT_EQ(call.body->at(0).term.arg(0).var_index(), 0u);
  const Plan& bids = *cnp.subplans[1];
  EXPECT_EQ(to_string(bids.goal_condition), "false");
  ASSERT_EQ(bids.subplans.size(), 1u);
  const Plan& propose = *bids.subplans[0];
  EXPECT_EQ(propose.trigger.literal.arg(0).var_index(), 0u);                 // Id, two levels up
  EXPECT_EQ(propose.context.operands()[0].var_index(), bids.var_count - 1);  // NP, of bids
  EXPECT_GE(propose.var_count, bids.var_count);
}

TEST(ParseSubPlans, an_empty_block_and_a_directive_after_a_plan) {
  const AgentProgram program = parse_subplans_ok("+!g <- a. { }\n+!h <- b.\n");
  ASSERT_EQ(program.plans.size(), 2u);
  EXPECT_TRUE(program.plans[0]->subplans.empty());
  // `{ register_function(...) }` after a plan stays a directive.
  const AgentProgram other = parse_subplans_ok(
      "+!g <- a.\n{ register_function(\"my.f\", 1, \"r\") }\nr(X, Y) :- Y = X * 2.\n+!h <- X = "
      "my.f(3).\n");
  ASSERT_EQ(other.plans.size(), 2u);
  EXPECT_TRUE(other.plans[0]->subplans.empty());
  EXPECT_EQ(other.functions.size(), 1u);
}

TEST(ParseSubPlans, a_missing_brace_is_an_error) {
  ParseResult<AgentProgram> result = parse_agent_text("+!g <- a. { +!h <- b.\n", "agent.asl");
  EXPECT_FALSE(result.ok());
}

TEST(ParseRegisterFunction, makes_the_name_a_function_from_the_directive_on) {
  const AgentProgram program = parse_subplans_ok(
      "+!before <- X = m.twice(3).\n"
      "{ register_function(\"m.twice\", 1, \"double\") }\n"
      "+!after <- X = m.twice(3) + 1; Y = m.twice(1, 2).\n");
  ASSERT_EQ(program.functions.size(), 1u);
  EXPECT_EQ(atom_name(program.functions[0].rule), "double");
  EXPECT_EQ(program.functions[0].arity, 1u);
  EXPECT_FALSE(program.plans[0]->body->at(0).term.operands()[1].is_expr());
  const Term& after = program.plans[1]->body->at(0).term.operands()[1];
  ASSERT_TRUE(after.is_expr());
  EXPECT_EQ(after.op(), Op::add);
  EXPECT_EQ(after.operands()[0].op(), Op::call);
  // Another arity is not the function.
  EXPECT_FALSE(program.plans[1]->body->at(1).term.operands()[1].is_expr());
}

TEST(ParseRegisterFunction, a_name_without_a_dot_is_not_registered_with_jasons_warning) {
  ParseResult<AgentProgram> result =
      parse_agent_text("{ register_function(\"f\", 1, \"r\") }\n", "a.asl");
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result.value->functions.empty());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].message,
            "The function f was not registered! A function must have a '.' in its name.");
}

TEST(ParseRegisterFunction, a_java_class_or_bad_arguments_are_errors) {
  EXPECT_FALSE(parse_agent_text("{ register_function(\"my.Fun\") }\n", "a.asl").ok());
  EXPECT_FALSE(parse_agent_text("{ register_function(f, 1, \"r\") }\n", "a.asl").ok());
}

}  // namespace
}  // namespace teamd
