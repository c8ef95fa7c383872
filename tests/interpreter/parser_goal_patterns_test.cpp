// Jason's goal-pattern directives ({ begin dg(g) } ... { end } and the others): the plans the
// parser makes of a block, compared with what Jason 3.3.2's .list_plans shows for the same
// blocks, in Jason's order, and the order in which their labels are numbered.
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/plan_text.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

AgentProgram parse_patterns_ok(std::string_view text) {
  ParseResult<AgentProgram> result = parse_agent_text(text, "agent.asl");
  std::string all;
  for (const Diagnostic& d : result.diagnostics) all += format_diagnostic(d) + "\n";
  EXPECT_TRUE(result.ok()) << all;
  return result.value ? *result.value : AgentProgram{};
}

std::vector<std::string> plan_texts(const AgentProgram& program) {
  std::vector<std::string> out;
  for (const PlanPtr& p : program.plans) out.push_back(plan_to_string(*p));
  return out;
}

TEST(GoalPatterns, dg_adds_the_declarative_goal_plans_around_the_block) {
  const AgentProgram program = parse_patterns_ok(
      "{ begin dg(g1) }\n+!g1 : b(_) <- .print(a).\n+!g1 <- .print(b).\n+!other <- true.\n{ end "
      "}\n");
  EXPECT_EQ(plan_texts(program), (std::vector<std::string>{
                                     "+!g1 : g1.",
                                     "+!g1 : .intend(g1).",
                                     "+!g1 : b(_0) <- .print(a); ?g1.",
                                     "+!g1 <- .print(b); ?g1.",
                                     "+!other.",
                                     "+g1 <- .succeed_goal(g1).",
                                 }));
  // Jason numbers the block's plans when it reads them, the directive's when it adds them.
  EXPECT_EQ(program.label_order, (std::vector<std::uint32_t>{3, 4, 0, 1, 2, 5}));
  // The directive's plans have no source file (no url on their labels).
  EXPECT_EQ(program.plans[0]->pos.file, atoms::nil);
  EXPECT_NE(program.plans[2]->pos.file, atoms::nil);
}

TEST(GoalPatterns, dg_appends_the_test_to_every_achieve_plan_that_unifies_by_name) {
  const AgentProgram program = parse_patterns_ok(
      "{ begin dg(tower(T)) }\n+!tower([T]) <- !on(T,table).\n+!tower([X,Y|T]) <- !tower([Y|T]).\n"
      "-!tower(_) <- true.\n{ end }\n");
  const auto texts = plan_texts(program);
  ASSERT_EQ(texts.size(), 6u);
  EXPECT_EQ(texts[0], "+!tower(T) : tower(T).");
  EXPECT_EQ(texts[2], "+!tower([T]) <- !on(T,table); ?tower([T]).");
  EXPECT_EQ(texts[3], "+!tower([X,Y|T]) <- !tower([Y|T]); ?tower([X,Y|T]).");
  EXPECT_EQ(texts[4].substr(0, 10), "-!tower(_0");
  EXPECT_NE(texts[4].find("<- ?tower(_"), std::string::npos) << texts[4];
}

TEST(GoalPatterns, ebdg_guards_each_plan_with_its_own_flag) {
  const AgentProgram program = parse_patterns_ok(
      "{ begin ebdg(g3) }\n+!g3 : b(X) <- .print(X).\n+!g3 <- .print(c).\n{ end }\n");
  EXPECT_EQ(plan_texts(program),
            (std::vector<std::string>{
                "+!g3 : g3.",
                "+!g3 : (not (p__f(1,g3)) & b(X)) <- +p__f(1,g3); .print(X); ?g3.",
                "+!g3 : not (p__f(2,g3)) <- +p__f(2,g3); .print(c); ?g3.",
                "-!g3 <- !g3.",
                "+g3 <- .abolish(p__f(_0,g3)); .succeed_goal(g3).",
                "-g3 <- .abolish(p__f(_0,g3)).",
            }));
}

TEST(GoalPatterns, bc_with_a_sub_directive_and_the_commitment_patterns) {
  const AgentProgram bc = parse_patterns_ok(
      "b(10).\n{ begin bc(at(X,Y), ebdg(at(X,Y))) }\n+!at(X,Y) : b(X) <- go(X,Y).\n"
      "+!at(X,Y) : not b(X) <- go(3,Y).\n{ end }\n");
  EXPECT_EQ(
      plan_texts(bc),
      (std::vector<std::string>{
          "+!at(X,Y) : at(X,Y).",
          "+!at(X,Y) : (not (p__f(1,at(X,Y))) & b(X)) <- +p__f(1,at(X,Y)); go(X,Y); ?at(X,Y).",
          "+!at(X,Y) : (not (p__f(2,at(X,Y))) & not (b(X))) <- +p__f(2,at(X,Y)); go(3,Y); "
          "?at(X,Y).",
          "-!at(X,Y) <- !at(X,Y).",
          "+at(X,Y) <- .abolish(p__f(_2,at(X,Y))); .succeed_goal(at(X,Y)).",
          "-at(X,Y) <- .abolish(p__f(_2,at(X,Y))).",
          "+!at(X,Y) <- !at(X,Y).",
      }));
  const auto smc =
      plan_texts(parse_patterns_ok("{ begin smc(g5, f5) }\n+!g5 <- .print(e).\n{ end }\n"));
  EXPECT_EQ(
      smc, (std::vector<std::string>{"+!g5 : g5.", "+!g5 : .intend(g5).", "+!g5 <- .print(e); ?g5.",
                                     "+g5 <- .succeed_goal(g5).", "-!g5 <- !g5.", "+!g5 <- !g5.",
                                     "+f5 <- .fail_goal(g5)."}));
  const auto rc =
      plan_texts(parse_patterns_ok("{ begin rc(g6, m6) }\n+!g6 <- .print(e).\n{ end }\n"));
  EXPECT_EQ(rc.back(), "-m6 <- .succeed_goal(g6).");
  const auto omc =
      plan_texts(parse_patterns_ok("{ begin omc(g7, f7, m7) }\n+!g7 <- .print(e).\n{ end }\n"));
  ASSERT_EQ(omc.size(), 9u);
  EXPECT_EQ(omc[6].rfind("+f7 : .intend(g7,intention(", 0), 0u) << omc[6];
  EXPECT_NE(omc[6].find("<- .fail_goal(G)."), std::string::npos) << omc[6];
  EXPECT_EQ(omc[7], "+f7 <- .drop_intention(g7).");
  EXPECT_EQ(omc[8], "-m7 <- .succeed_goal(g7).");
}

TEST(GoalPatterns, mg_believes_the_goal_and_sga_ignores_the_block) {
  const AgentProgram mg =
      parse_patterns_ok("{ begin mg(g8) }\n+!g8 <- .print(e).\ninner(1).\n{ end }\n");
  const auto texts = plan_texts(mg);
  ASSERT_EQ(texts.size(), 7u);
  EXPECT_EQ(texts.back(), "-g8 <- !g8.");
  ASSERT_EQ(mg.beliefs.size(), 1u);  // the block's own belief is left out, as in Jason
  EXPECT_EQ(to_string(mg.beliefs[0].head), "g8");

  const AgentProgram sga = parse_patterns_ok(
      "{ begin sga(\"+go(X,Y)\", \"(at(home) & not c)\", at(X,Y)) }\n+!ignored.\n{ end }\n");
  EXPECT_EQ(plan_texts(sga),
            (std::vector<std::string>{
                "+go(X,Y) : (not (f__l(_2)) & (at(home) & not (c))) <- !f__g(at(X,Y)).",
                "+go(X,Y) : (f__l(_2) & (at(home) & not (c))) <- +f__l(at(X,Y)).",
                "+!f__g(at(X,Y)) <- +f__l(at(X,Y)); !at(X,Y); -f__l(at(X,Y)).",
                "-!f__g(at(X,Y)) <- -f__l(at(X,Y)).",
                "-f__l(at(X,Y)) : f__l(at(X,Y)) <- !f__g(at(X,Y)).",
            }));
}

TEST(GoalPatterns, blocks_nest_with_namespaces_and_each_other) {
  const AgentProgram program = parse_patterns_ok(
      "+!first.\n{ begin bc(g) }\n{ begin namespace(n) }\n+!h.\n{ end }\n+!g <- a.\n{ end "
      "}\n+!last.\n");
  const auto texts = plan_texts(program);
  ASSERT_EQ(texts.size(), 9u);
  EXPECT_EQ(texts[0], "+!first.");
  EXPECT_EQ(texts[3], "+!n::h.");
  EXPECT_EQ(texts[4], "+!g <- a; ?g.");
  EXPECT_EQ(texts.back(), "+!last.");
}

}  // namespace
}  // namespace teamd
