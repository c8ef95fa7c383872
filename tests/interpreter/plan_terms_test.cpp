// Plan, trigger and body terms (terms/plan_term.h): parsed from braces in the enclosing
// plan's variables, unified by structure, printed as Jason 3.3.2 prints them, and turned
// back into plans.
#include <gtest/gtest.h>

#include "agent/plan_text.h"
#include "logic/unify.h"
#include "program/plan_as_term.h"
#include "stdlib_fixture_test.h"
#include "syntax/parse.h"
#include "terms/plan_term.h"
#include "terms/term_print.h"

namespace teamd::testing {
namespace {

Term parsed(std::string_view text) {
  ParseResult<Term> result = parse_term(text);
  EXPECT_TRUE(result.ok()) << text;
  return result.value ? *result.value : Term();
}

TEST(PlanTerms, BracedPlansTriggersAndBodiesAreStructures) {
  const Term plan = parsed("{ @p[a] +!g(X) : X > 1 <- .print(X); !h(X) }");
  ASSERT_TRUE(is_plan_term(plan));
  EXPECT_EQ(to_string(plan.arg(0)), "p[a]");
  ASSERT_TRUE(is_trigger_term(plan.arg(1)));
  EXPECT_EQ(to_string(plan.arg(1)), "+!g(X)");  // a plan's parts print without braces
  EXPECT_EQ(to_string(plan.arg(2)), "(X > 1)");
  EXPECT_EQ(body_formulas(plan.arg(3)).size(), 2u);
  EXPECT_EQ(to_string(plan), "{ @p[a] +!g(X) : (X > 1) <- .print(X); !h(X) }");

  const Term trigger = parsed("{+!act(Y)}");
  ASSERT_TRUE(is_trigger_term(trigger));
  EXPECT_EQ(to_string(trigger), "{ +!act(Y) }");
  const Term body = parsed("{ !a; ?b; -+c(1) }");
  ASSERT_TRUE(is_body_term(body));
  EXPECT_EQ(to_string(body), "{ !a; ?b; -+c(1) }");
  EXPECT_EQ(to_string(parsed("{}")), "{ }");
  // Without a label and a context: `nolabel` and `true` (Jason's Plan.getTerm).
  const Term bare = parsed("{ +b <- .print(x) }");
  EXPECT_EQ(atom_name(bare.arg(0).atom_id()), "nolabel");
  EXPECT_EQ(to_string(bare), "{ +b <- .print(x) }");
}

TEST(PlanTerms, VariablesAreTheEnclosingClausesVariables) {
  const Term t = parsed("f(X, {@L +!g(X) <- .print(X, L)})");
  const Term& x = t.arg(0);
  const Term& plan = t.arg(1);
  ASSERT_TRUE(x.is_var());
  EXPECT_EQ(plan.arg(1).arg(1).arg(0).var_index(), x.var_index());
  EXPECT_TRUE(plan.arg(0).is_var());
}

TEST(PlanTerms, ControlStatementsPrintAsJasonsInternalActionsAndReadBack) {
  const Term plan = parsed(
      "{ +!g(X) <- if (X > 1) { .print(a) } else { .print(b); !c }; while (X < 0) { .print(w) } }");
  EXPECT_EQ(
      to_string(plan),
      "{ +!g(X) <- .if_then_else((X > 1),.print(a),.print(b); !c); .loop((X < 0),.print(w)) }");
  auto back = plan_from_term(plan);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ((*back)->body->size(), 2u);
  EXPECT_EQ((*back)->body->at(0).kind, StepKind::if_);
  EXPECT_EQ((*back)->body->at(1).kind, StepKind::while_);
  EXPECT_EQ(plan_to_string(**back),
            "+!g(X) <- if ((X > 1)) { .print(a) } else { .print(b); !c }; while ((X < 0)) { "
            ".print(w) }.");
}

TEST(PlanTerms, UnifyByStructure) {
  Bindings env;
  const Term pattern = parsed("{@L +!T : C <- B}");
  const Term plan = parsed("{@lab[a] +!foo(1) <- .print(1); !bar}");
  env.allocate(var_span(pattern));
  ASSERT_TRUE(unify(pattern, 0, plan, 0, env));
  EXPECT_EQ(to_string(resolve(Term::var(0, intern("L")), 0, env)), "lab[a]");
  EXPECT_EQ(to_string(resolve(Term::var(1, intern("T")), 0, env)), "foo(1)");
  EXPECT_EQ(to_string(resolve(Term::var(2, intern("C")), 0, env)), "true");
  EXPECT_EQ(to_string(resolve(Term::var(3, intern("B")), 0, env)), ".print(1); !bar");

  Bindings other;
  EXPECT_FALSE(unify(parsed("{@other +!foo(_)}"), 0, plan, 0, other));
  EXPECT_FALSE(unify(parsed("{+!a}"), 0, parsed("{-!a}"), 0, other));
  EXPECT_TRUE(unify(parsed("{+!a(1)}"), 0, parsed("{+!a(1)}"), 0, other));
}

TEST(PlanTerms, ABodyUnifiesAsAChainOfFormulas) {
  Bindings env;
  const Term pattern = parsed("{H; R}");
  env.allocate(var_span(pattern));
  ASSERT_TRUE(unify(pattern, 0, parsed("{ a; b }"), 0, env));
  EXPECT_EQ(to_string(resolve(Term::var(0, intern("H")), 0, env)), "a");
  EXPECT_EQ(to_string(resolve(Term::var(1, intern("R")), 0, env)), "{ b }");
  Bindings one;
  one.allocate(var_span(pattern));
  ASSERT_TRUE(unify(pattern, 0, parsed("{ !g }"), 0, one));
  // The rest of a one-formula body is the empty body, which Jason prints as nothing.
  EXPECT_EQ(to_string(resolve(Term::var(1, intern("R")), 0, one)), "");
  // A plan's body (the part form) unifies with a braced one.
  const Term library = plan_to_term(**parse_plan("+!g <- .print(x); !h.").value);
  Bindings parts;
  parts.allocate(var_span(pattern));
  ASSERT_TRUE(unify(pattern, 0, library.arg(3), 0, parts));
  EXPECT_EQ(to_string(resolve(Term::var(0, intern("H")), 0, parts)), ".print(x)");
  EXPECT_EQ(to_string(resolve(Term::var(1, intern("R")), 0, parts)), "!h");
}

TEST(PlanTerms, PlanFromTermKeepsDistinctVariablesOfOneName) {
  // Two different variables, both named X (one from each side of a unification).
  const Term plan = Term::structure(
      plan_term_functor(),
      {Term::atom(nolabel_atom()),
       trigger_to_term(Trigger{
           TriggerOp::add, TriggerType::achieve,
           Term::structure(intern("g"), {Term::var(0, intern("X")), Term::var(1, intern("X"))})}),
       Term::atom(atoms::true_), empty_body_term()});
  auto back = plan_from_term(plan);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ((*back)->var_count, 2u);
  EXPECT_EQ(to_string((*back)->trigger), "+!g(X,X)");
}

TEST(PlanTerms, AVariableLabelOnlyInAPlanTerm) {
  const ParseResult<AgentProgram> program = parse_agent_text("@L +!g <- true.\n", "x.asl");
  EXPECT_FALSE(program.ok());
  EXPECT_TRUE(parse_agent_text("+!g <- P = {@L[a] +!h <- true}; .print(P).\n", "x.asl").ok());
}

TEST(PlanTerms, InAnAgent) {
  EXPECT_EQ(
      mismatched_cases(
          {
              {"P = {@l[a] +!g(X) : X > 1 <- .print(X); !h}; P =.. [L, T, C, B]; .print(L, \" \", "
               "T, \" \", C, \" \", B)",
               {"l[a] +!g(X) (X > 1) .print(X); !h"}},
              {"P =.. [lx, {+!zz}, true, {.print(zz)}]; .print(P)", {"@lx +!zz <- .print(zz)."}},
              {"Z = 5; Q = {+!q(Z) <- .print(Z)}; .print(Q); .add_plan(Q); !q(5)",
               {"{ +!q(5) <- .print(5) }", "5"}},
              // A formula taken from a body runs as written.
              {"{!g(1); +b(2); .print(b)} = {H1; R1}; H1; R1 = {H2; R3}; H2; R3 = {H3; _}; H3; "
               "?b(Y); .print(Y)",
               {"g 1", "b", "2"}},
              // A variable first met inside braces is the plan's own (?b(Y) binds the Y printed).
              {"{?b(Y)} = {H; _}; H; .print(H, \" \", Y)", {"?b(7) 7"}},
              {".relevant_plans({+!g(_)}, [P]); P = {@L +!T : C <- B}; .print(T, \" \", B)",
               {"g(_6) .print(g,\" \",_6)"}},
          },
          "b(7).\n+!g(N) <- .print(g, \" \", N)."),
      "");
}

}  // namespace
}  // namespace teamd::testing
