// parse_term and parse_formula: every term construct, operator precedence, lowering
// rules (negative numbers, arithmetic functions, plan terms), variable numbering.
#include <gtest/gtest.h>

#include "agent/plan_text.h"
#include "syntax/parse.h"
#include "terms/plan_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string printed(std::string_view text) {
  const ParseResult<Term> result = parse_term(text);
  if (!result.ok()) {
    std::string all;
    for (const Diagnostic& d : result.diagnostics) all += format_diagnostic(d) + "\n";
    return "ERROR: " + all;
  }
  return to_string(*result.value);
}

struct Case {
  const char* input;
  const char* expected;
};

class TermPrinting : public ::testing::TestWithParam<Case> {};

TEST_P(TermPrinting, a_term_parses_and_prints_as_jason_would) {
  EXPECT_EQ(printed(GetParam().input), GetParam().expected) << GetParam().input;
}

INSTANTIATE_TEST_SUITE_P(
    Terms, TermPrinting,
    ::testing::Values(
        Case{"a", "a"}, Case{"'Quoted Atom'", "'Quoted Atom'"}, Case{"f(a, b)", "f(a,b)"},
        Case{"42", "42"}, Case{"2.5", "2.5"}, Case{"1.0e3", "1000"}, Case{"1e-4", "1.0E-4"},
        Case{"-3", "-3"}, Case{"- 3", "-3"}, Case{"\"a \\\"q\\\" \\\\ b\"", "\"a \"q\" \\\\ b\""},
        Case{"[]", "[]"}, Case{"[a, b | T]", "[a,b|T]"}, Case{"[1, [2, 3]]", "[1,[2,3]]"},
        Case{"p(X)[source(self), a]", "p(X)[a,source(self)]"}, Case{"p[b, a, b]", "p[a,b]"},
        Case{"~p(1)", "~p(1)"}, Case{".print(x)", ".print(x)"}, Case{"math.abs(X)", "math.abs(X)"},
        Case{"lib.act(1)", "lib.act(1)"}, Case{"true", "true"}, Case{"begin", "begin"},
        // arithmetic: ** binds tighter than * / div mod, which bind tighter than + -
        Case{"1 + 2 * 3", "(1+(2*3))"}, Case{"(1 + 2) * 3", "((1+2)*3)"},
        Case{"10 - 2 - 3", "((10-2)-3)"}, Case{"2 ** 3 ** 2", "(2**(3**2))"},
        Case{"2 * 3 ** 2", "(2*(3**2))"}, Case{"7 div 2 mod 3", "((7 div 2) mod 3)"},
        Case{"X / 2", "(X/2)"}, Case{"-X", "(-X)"}, Case{"-(1)", "-1"}, Case{"X-1", "(X-1)"},
        Case{"((((1))))", "1"},
        // relational and logical: not > & > |, relational tighter than logical
        Case{"X > 3", "(X > 3)"}, Case{"X \\== Y", "(X \\== Y)"},
        Case{"L =.. [F, A, N]", "(L =.. [F,A,N])"}, Case{"a & b | c", "((a & b) | c)"},
        Case{"a | b & c", "(a | (b & c))"}, Case{"a & b & c", "(a & (b & c))"},
        Case{"not a & b", "(not (a) & b)"}, Case{"X = Y + 1", "(X = (Y+1))"},
        Case{"X <= 3 & Y >= 2", "((X <= 3) & (Y >= 2))"}, Case{"f(X > 1)", "f((X > 1))"},
        Case{"f(\"s\", 1.5, [x])", "f(\"s\",1.5,[x])"},
        // annotated and negated variables
        Case{"X[a]", "X[a]"}, Case{"X[b, a | T]", "X[a,b|T]"}, Case{"~X", "~X"},
        Case{"~ X[a]", "~X[a]"}, Case{"f(_[code_line(L)], ~Y)", "f(_0[code_line(L)],~Y)"},
        Case{"X[a] = p", "(X[a] = p)"},
        // rule terms
        Case{"{a :- b & c}", "{ a :- (b & c) }"},
        Case{"[{x(V) :- V > 10}]", "[{ x(V) :- (V > 10) }]"}));

TEST(ParseTerm, arithmetic_function_calls_become_call_expressions) {
  const Term abs = *parse_term("math.abs(-4)").value;
  ASSERT_TRUE(abs.is_expr());
  EXPECT_EQ(abs.op(), Op::call);
  EXPECT_EQ(atom_name(abs.function()), "math.abs");
  EXPECT_EQ(abs.operands()[0].number_value(), -4);

  const Term length1 = *parse_term(".length(L)").value;
  EXPECT_TRUE(length1.is_expr());
  const Term length2 = *parse_term(".length(L, N)").value;
  EXPECT_TRUE(length2.is_structure()) << ".length/2 is an internal action";
  EXPECT_TRUE(parse_term("math.pi").value->is_expr());
}

TEST(ParseTerm, a_unary_minus_on_a_number_is_a_negative_number) {
  const Term t = *parse_term("-3").value;
  ASSERT_TRUE(t.is_number());
  EXPECT_EQ(t.number_value(), -3);
  const Term e = *parse_term("-X").value;
  ASSERT_TRUE(e.is_expr());
  EXPECT_EQ(e.op(), Op::neg);
}

TEST(ParseTerm, strings_unescape) {
  EXPECT_EQ(parse_term("\"a\\nb\\tc\"").value->string_value(), "a\nb\\tc");  // Jason keeps \t
}

TEST(ParseTerm, variables_are_numbered_in_order_and_each_underscore_is_fresh) {
  const Term t = *parse_term("f(X, Y, X, _, _)").value;
  EXPECT_EQ(t.arg(0).var_index(), 0u);
  EXPECT_EQ(t.arg(1).var_index(), 1u);
  EXPECT_EQ(t.arg(2).var_index(), 0u);
  EXPECT_EQ(t.arg(3).var_index(), 2u);
  EXPECT_EQ(t.arg(4).var_index(), 3u);
  EXPECT_EQ(t.arg(3).var_name(), atoms::anonymous);
  EXPECT_EQ(atom_name(t.arg(0).var_name()), "X");
}

TEST(ParseTerm, braced_plans_triggers_and_bodies_become_plan_terms) {
  const Term t = *parse_term(".add_plan({ @p +!g(X) : X > 1 <- .print(X) }, self, begin)").value;
  const Term& plan = t.arg(0);
  ASSERT_TRUE(is_plan_term(plan));
  EXPECT_EQ(to_string(plan), "{ @p +!g(X) : (X > 1) <- .print(X) }");
  const Term trigger = *parse_term("{+!act(_)}").value;
  EXPECT_TRUE(is_trigger_term(trigger));
  const Term body = *parse_term("{ !a; !b }").value;
  EXPECT_TRUE(is_body_term(body));

  // The runtime turns the term back into a plan.
  auto reparsed = plan_from_term(plan);
  ASSERT_TRUE(reparsed);
  EXPECT_EQ(to_string((*reparsed)->trigger), "+!g(X)");
}

TEST(ParseTerm, bad_terms_are_diagnostics_not_exceptions) {
  for (const char* bad :
       {"", "f(", "f(a,)", "[1,2", "a b", "1 +", "\"open", "X[", "ns::(1)", "~X(1)", ")"}) {
    const ParseResult<Term> result = parse_term(bad);
    EXPECT_FALSE(result.ok()) << bad;
    EXPECT_FALSE(result.diagnostics.empty()) << bad;
  }
}

TEST(ParseTerm, error_columns_point_at_the_problem) {
  const ParseResult<Term> result = parse_term("f(a, )");
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].line, 1u);
  EXPECT_EQ(result.diagnostics[0].column, 6u);
  EXPECT_EQ(result.diagnostics[0].message, "expected a term but found ')'");
}

TEST(ParseFormula, accepts_formulas_and_rejects_plain_values) {
  EXPECT_TRUE(parse_formula("a(X) & X > 3 | not b").ok());
  EXPECT_TRUE(parse_formula("X").ok());
  EXPECT_TRUE(parse_formula(".member(X, [1,2])").ok());
  EXPECT_FALSE(parse_formula("1 + 2").ok());
  EXPECT_FALSE(parse_formula("\"text\"").ok());
}

}  // namespace
}  // namespace teamd
