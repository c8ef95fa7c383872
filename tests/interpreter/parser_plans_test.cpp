// Agent programs: beliefs, rules, goals, plans, and every kind of body step, with
// positions, labels, variable numbering and the lowering of plain formulas.
#include <gtest/gtest.h>

#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

AgentProgram parse_ok(std::string_view text) {
  ParseResult<AgentProgram> result = parse_agent_text(text, "agent.asl");
  std::string all;
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Diagnostic::Severity::error) all += format_diagnostic(d) + "\n";
  EXPECT_TRUE(result.ok()) << all;
  return result.value ? *result.value : AgentProgram{};
}

const Plan& only_plan(const AgentProgram& program) {
  EXPECT_EQ(program.plans.size(), 1u);
  return *program.plans.at(0);
}

TEST(ParseAgent, an_empty_file_is_a_valid_empty_agent) {
  const AgentProgram program = parse_ok("");
  EXPECT_TRUE(program.beliefs.empty());
  EXPECT_TRUE(program.plans.empty());
  parse_ok("  // just a comment\n/* and a block */\n");
}

TEST(ParseAgent, beliefs_rules_and_initial_goals) {
  const AgentProgram program = parse_ok(
      "b(1). ~rain. price(a, 10)[source(market)].\n"
      "a(X) :- b(X) & X > 3.\n"
      "!start. !go(1).\n");
  ASSERT_EQ(program.beliefs.size(), 4u);
  EXPECT_FALSE(program.beliefs[0].is_rule());
  EXPECT_EQ(to_string(program.beliefs[1].head), "~rain");
  EXPECT_EQ(to_string(program.beliefs[2].head), "price(a,10)[source(market)]");
  EXPECT_TRUE(program.beliefs[3].is_rule());
  EXPECT_EQ(to_string(program.beliefs[3].body), "(b(X) & (X > 3))");
  EXPECT_EQ(program.beliefs[3].var_count, 1u);
  ASSERT_EQ(program.goals.size(), 2u);
  EXPECT_EQ(to_string(program.goals[1].literal), "go(1)");
  EXPECT_EQ(program.goals[1].pos.line, 3u);
  EXPECT_EQ(program.goals[1].pos.column, 9u);
}

TEST(ParseAgent, plan_parts_labels_and_triggers) {
  const AgentProgram program = parse_ok(
      "@p1[atomic, prio(2)] +!g(X) : X > 1 <- .print(X).\n"
      "-!g(X)[error(E)] <- true.\n"
      "+?info(V) <- V = 42.\n"
      "+~rain.\n"
      "-b(_)[source(A)] : A \\== self.\n");
  ASSERT_EQ(program.plans.size(), 5u);
  const Plan& p1 = *program.plans[0];
  EXPECT_EQ(to_string(p1.label), "p1[atomic,prio(2)]");
  EXPECT_TRUE(p1.atomic);
  EXPECT_EQ(to_string(p1.trigger), "+!g(X)");
  EXPECT_EQ(to_string(p1.context), "(X > 1)");
  EXPECT_EQ(p1.var_count, 1u);
  ASSERT_EQ(p1.var_names.size(), 1u);
  EXPECT_EQ(atom_name(p1.var_names[0]), "X");
  EXPECT_EQ(p1.pos.line, 1u);
  EXPECT_EQ(p1.pos.column, 1u);
  EXPECT_EQ(atom_name(p1.pos.file), "agent.asl");

  const Plan& p2 = *program.plans[1];
  EXPECT_TRUE(p2.label.is_nil());
  EXPECT_FALSE(p2.atomic);
  EXPECT_EQ(p2.trigger.op, TriggerOp::remove);
  EXPECT_EQ(p2.trigger.type, TriggerType::achieve);
  EXPECT_EQ(to_string(p2.context), "true");
  ASSERT_NE(p2.body, nullptr);
  EXPECT_TRUE(p2.body->empty()) << "`<- true` is an empty body";

  EXPECT_EQ(program.plans[2]->trigger.type, TriggerType::test);
  EXPECT_EQ(to_string(program.plans[3]->trigger), "+~rain");
  EXPECT_TRUE(program.plans[3]->body->empty());
  EXPECT_EQ(program.plans[4]->var_count, 2u);
  EXPECT_TRUE(parse_ok("@[atomic] +!a <- x.").plans[0]->atomic);
}

TEST(ParseAgent, variable_and_goal_state_triggers) {
  const AgentProgram program = parse_ok(
      "+!X[h] <- .print(X).\n"
      "-!P[error(E)] <- .print(E).\n"
      "+B <- .print(B).\n"
      "^!G[state(S)] <- .print(G, S).\n"
      "^?g(1)[state(achieved)].\n"
      "+~X <- .print(X).\n");
  ASSERT_EQ(program.plans.size(), 6u);
  EXPECT_EQ(to_string(program.plans[0]->trigger), "+!X[h]");
  EXPECT_EQ(to_string(program.plans[1]->trigger), "-!P[error(E)]");
  EXPECT_EQ(program.plans[1]->var_count, 2u);
  EXPECT_TRUE(program.plans[2]->trigger.literal.is_var());
  EXPECT_EQ(program.plans[3]->trigger.op, TriggerOp::goal_state);
  EXPECT_EQ(program.plans[3]->trigger.type, TriggerType::achieve);
  EXPECT_EQ(to_string(program.plans[3]->trigger), "^!G[state(S)]");
  EXPECT_EQ(program.plans[4]->trigger.type, TriggerType::test);
  EXPECT_EQ(to_string(program.plans[4]->trigger), "^?g(1)[state(achieved)]");
  EXPECT_EQ(to_string(program.plans[5]->trigger), "+~X");
}

TEST(ParseAgent, simple_body_steps_get_their_kinds_and_positions) {
  const AgentProgram program = parse_ok(
      "+!g <- act(1); .print(\"x\"); lib.do(2); !sub; !!spawn; ?b(X);\n"
      "  +b(1); ++b(2); +<b(3); +>b(4); -b(5); --b(6); -+b(7);\n"
      "  X = 1 + 2; X > 3; not b(1); true; .wait(10).\n");
  const Body& body = *only_plan(program).body;
  const std::vector<StepKind> kinds{
      StepKind::action,         StepKind::internal_action,      StepKind::internal_action,
      StepKind::achieve,        StepKind::achieve_new_focus,    StepKind::test,
      StepKind::add_belief,     StepKind::add_belief_new_focus, StepKind::add_belief_front,
      StepKind::add_belief_end, StepKind::remove_belief,        StepKind::remove_belief_new_focus,
      StepKind::replace_belief, StepKind::constraint,           StepKind::constraint,
      StepKind::constraint,     StepKind::internal_action};
  ASSERT_EQ(body.size(), kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) EXPECT_EQ(body[i].kind, kinds[i]) << "step " << i;
  EXPECT_EQ(to_string(body[0].term), "act(1)");
  EXPECT_EQ(to_string(body[13].term), "(X = (1+2))");
  EXPECT_EQ(body[0].pos.line, 1u);
  EXPECT_EQ(body[0].pos.column, 8u);
  EXPECT_EQ(body[6].pos.line, 2u);
  EXPECT_EQ(body[6].pos.column, 3u);
  EXPECT_EQ(body[7].pos.column, 10u);
}

TEST(ParseAgent, control_statements_with_and_without_semicolons) {
  const AgentProgram program = parse_ok(
      "+!g <- if (X > 1) { a } elif (X == 1) { b; } else { c; d };\n"
      "       while (c(C) & C < 3) { -+c(C+1) }\n"
      "       for (.range(I, 1, 3)) { .print(I) }\n"
      "       if (false) { }\n"
      "       .print(done).\n");
  const Body& body = *only_plan(program).body;
  ASSERT_EQ(body.size(), 5u);
  EXPECT_EQ(body[0].kind, StepKind::if_);
  ASSERT_EQ(body[0].branches.size(), 2u);
  EXPECT_EQ(to_string(body[0].branches[1].condition), "(X == 1)");
  ASSERT_NE(body[0].else_body, nullptr);
  EXPECT_EQ(body[0].else_body->size(), 2u);
  EXPECT_EQ(body[1].kind, StepKind::while_);
  EXPECT_EQ(body[1].branches[0].body->at(0).kind, StepKind::replace_belief);
  EXPECT_EQ(body[2].kind, StepKind::for_);
  EXPECT_EQ(body[2].pos.line, 3u);
  EXPECT_EQ(body[2].pos.column, 8u);
  EXPECT_EQ(body[3].kind, StepKind::if_);
  EXPECT_TRUE(body[3].branches[0].body->empty());
  EXPECT_EQ(body[3].else_body, nullptr);
  EXPECT_EQ(body[4].kind, StepKind::internal_action);
}

TEST(ParseAgent, fork_join_binds_and_tighter_than_or_and_takes_groups) {
  const AgentProgram program =
      parse_ok("+!g <- !a |&| !b |&| !c; (!d; !e) ||| !f |&| !h; .print(x).\n");
  const Body& body = *only_plan(program).body;
  ASSERT_EQ(body.size(), 3u);
  EXPECT_EQ(body[0].kind, StepKind::fork_and);
  EXPECT_EQ(body[0].branches.size(), 3u);
  EXPECT_TRUE(body[0].branches[0].condition.is_nil());
  EXPECT_EQ(body[1].kind, StepKind::fork_or);
  ASSERT_EQ(body[1].branches.size(), 2u);
  EXPECT_EQ(body[1].branches[0].body->size(), 2u) << "a group is the branch body";
  ASSERT_EQ(body[1].branches[1].body->size(), 1u);
  EXPECT_EQ(body[1].branches[1].body->at(0).kind, StepKind::fork_and);
}

TEST(ParseAgent, variables_are_numbered_across_label_trigger_context_and_body) {
  // The program must outlive the reference into it.
  const AgentProgram program =
      parse_ok("@l[source(S)] +!g(X, _) : b(X, Y) <- Z = X + Y; .print(Z, S, _).");
  const Plan& plan = only_plan(program);
  EXPECT_EQ(plan.var_count, 6u);  // S=0 X=1 _=2 Y=3 Z=4 _=5
  EXPECT_EQ(plan.trigger.literal.arg(0).var_index(), 1u);
  EXPECT_EQ(plan.context.arg(1).var_index(), 3u);
}

TEST(ParseAgent, plan_terms_in_bodies_and_belief_style_plan_updates) {
  const AgentProgram program =
      parse_ok("+!g <- .relevant_plans({+!act(_)}, _, L); +{ +!h <- x }; -{ +!h <- x }.\n");
  const Body& body = *only_plan(program).body;
  ASSERT_EQ(body.size(), 3u);
  EXPECT_EQ(to_string(body[0].term.arg(0)), "{ +!act(_0) }");
  EXPECT_EQ(body[1].kind, StepKind::internal_action);
  EXPECT_EQ(to_string(body[1].term), ".add_plan({ +!h <- x },self,begin)");
  EXPECT_EQ(to_string(body[2].term), ".remove_plan({ +!h <- x })");
}

TEST(ParseAgent, comments_are_allowed_anywhere) {
  const AgentProgram program =
      parse_ok("/* head */ +!g /* t */ : /* c */ true // line\n <- a; /* mid */ b // end\n.");
  EXPECT_EQ(only_plan(program).body->size(), 2u);
}

TEST(ParsePlan, a_plan_string_with_or_without_final_dot) {
  ParseResult<PlanPtr> with_dot =
      parse_plan("+!greet(X)[source(A)] <- .print(\"hello \", X); .send(A, tell, greeted).");
  ASSERT_TRUE(with_dot.ok());
  EXPECT_EQ((*with_dot.value)->body->size(), 2u);
  EXPECT_TRUE(parse_plan("@p +!a : b <- c").ok());
  ParseResult<PlanPtr> trigger_only = parse_plan("+!act(_)");
  ASSERT_TRUE(trigger_only.ok());
  EXPECT_TRUE((*trigger_only.value)->body->empty());
  EXPECT_FALSE(parse_plan("+!a <- b c").ok());
  EXPECT_FALSE(parse_plan("hello").ok());
}

TEST(ParseAgent, a_singleton_variable_in_a_plan_is_a_warning) {
  const ParseResult<AgentProgram> result =
      parse_agent_text("+!g(X, _Y, _) <- .print(Z, done).\n", "s.asl");
  ASSERT_TRUE(result.ok()) << "warnings do not make a program invalid";
  std::vector<std::string> names;
  for (const Diagnostic& d : result.diagnostics) {
    EXPECT_EQ(d.severity, Diagnostic::Severity::warning);
    names.push_back(d.message.substr(0, d.message.find(" in ")));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"singleton variable 'X'", "singleton variable 'Z'"}));
  EXPECT_EQ(result.diagnostics.at(0).column, 5u);
  EXPECT_EQ(format_diagnostic(result.diagnostics.at(1)),
            "s.asl:1:25: warning: singleton variable 'Z' in the plan for '+!g(X,_Y,_2)' "
            "(use _Z or _ if this is intended)\n"
            "+!g(X, _Y, _) <- .print(Z, done).\n"
            "                        ^");
}

TEST(ParseAgent, fork_steps_are_positioned_at_their_first_operand) {
  const ParseResult<AgentProgram> result =
      parse_agent_text("+!g <- a;\n   b |&| c;\n  (d ||| e) ||| f;\n  g.", "f.asl");
  ASSERT_TRUE(result.ok());
  const Body& body = *result.value->plans.at(0)->body;
  ASSERT_EQ(body.size(), 4u);
  const auto at = [](const Step& s) {
    return std::to_string(s.pos.line) + ":" + std::to_string(s.pos.column);
  };
  EXPECT_EQ(body[1].kind, StepKind::fork_and);
  EXPECT_EQ(at(body[1]), "2:4");
  EXPECT_EQ(at(body[1].branches.at(1).body->at(0)), "2:10");
  EXPECT_EQ(body[2].kind, StepKind::fork_or);
  EXPECT_EQ(at(body[2]), "3:3") << "the group's parenthesis";
  EXPECT_EQ(at(body[2].branches.at(0).body->at(0)), "3:4") << "the inner fork, at d";
  EXPECT_EQ(at(body[2].branches.at(1).body->at(0)), "3:17");
  EXPECT_EQ(at(body[3]), "4:3");
}

}  // namespace
}  // namespace teamd
