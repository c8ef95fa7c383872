// Syntax errors at exact positions, the constructs rejected as "not supported", and
// malformed input: binary data, 10,000-level nesting, long operator chains, 10 MB files.
#include <gtest/gtest.h>

#include <string>

#include "syntax/parse.h"

namespace teamd {
namespace {

Diagnostic first_error(std::string_view text, const ParseOptions& options = {}) {
  const ParseResult<AgentProgram> result = parse_agent_text(text, "bad.asl", options);
  EXPECT_FALSE(result.ok()) << text;
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Diagnostic::Severity::error) return d;
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

struct ErrorCase {
  const char* text;
  std::uint32_t line;
  std::uint32_t column;
  const char* message;  // the start of the message
};

class SyntaxErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SyntaxErrors, are_reported_at_the_exact_line_and_column) {
  const ErrorCase& c = GetParam();
  const Diagnostic d = first_error(c.text);
  EXPECT_EQ(d.file, "bad.asl");
  EXPECT_EQ(d.line, c.line) << c.text << "\n" << format_diagnostic(d);
  EXPECT_EQ(d.column, c.column) << c.text << "\n" << format_diagnostic(d);
  EXPECT_EQ(d.message.rfind(c.message, 0), 0u) << d.message;
}

INSTANTIATE_TEST_SUITE_P(
    Positions, SyntaxErrors,
    ::testing::Values(
        ErrorCase{"b(1).\nc(2)\nd(3).", 3, 1, "expected '.' but found 'd'"},
        ErrorCase{"+!g <- .print(\"a\";\n  b.", 1, 18, "expected ')' but found ';'"},
        ErrorCase{"+!g <- a b.", 1, 10, "expected ';' but found 'b'"},
        ErrorCase{"+!g <- X = 1 + .", 1, 16, "expected a term"},
        ErrorCase{"+!g <- if (x) { a.", 1, 18, "expected '}' but found '.'"},
        ErrorCase{"+!g <- if x { a }.", 1, 11, "expected '(' but found 'x'"},
        ErrorCase{"+!g : <- a.", 1, 7, "expected a term"},
        ErrorCase{"!.", 1, 2, "expected a literal"},
        ErrorCase{"b(1).\n\n   123.", 3, 4,
                  "expected a belief, rule, initial goal, plan or directive"},
        ErrorCase{"+!g <- .print(\"x\").\n+!h <- [1,2.\n", 2, 12, "expected ']' but found '.'"},
        ErrorCase{"p :- .", 1, 6, "expected a term"},
        ErrorCase{"+!g <- \"text\".", 1, 8, "expected a body formula, found a string"},
        ErrorCase{"\t+!g <- x", 1, 10, "expected '.' but found the end of the input"},
        // rejected constructs
        ErrorCase{"ns::(1).", 1, 5, "expected a literal or a variable after '::'"},
        ErrorCase{"{ end }", 1, 1, "{ end } without a { begin ... }"},
        ErrorCase{"{ begin foo(x) }\n{ end }", 1, 9, "unsupported block directive 'foo'"},
        ErrorCase{"{ begin dg(x) }\n+!x.", 1, 9, "{ begin dg(x) } has no { end }"},
        ErrorCase{"{ begin smc(g) } { end }", 1, 9, "smc takes 2 arguments, not 1"},
        ErrorCase{"{ begin bc(g, foo(g)) } { end }", 1, 9,
                  "the second argument of bc must be a goal-pattern"},
        ErrorCase{"{ begin dg(1) } { end }", 1, 9, "the argument 1 of dg must be a literal, not 1"},
        ErrorCase{"{ begin sga(a, \"c\", g) } { end }", 1, 9,
                  "sga expects a trigger and a context as strings"},
        ErrorCase{"{ namespace(x, secret) }", 1, 16,
                  "the second argument of namespace must be local or global"},
        ErrorCase{"+!g : c <: <- a.", 1, 12, "expected a term"},
        ErrorCase{"{ register_function(f) }", 1, 3,
                  "register_function of a Java class is not supported"},
        ErrorCase{"{ set(x) }", 1, 3, "unsupported directive 'set'"},
        ErrorCase{"^g <- a.", 1, 2, "expected '!' or '?' (^!g, ^?g) but found 'g'"},
        ErrorCase{"+!g <- X = {a :- }.", 1, 18, "expected a term but found '}'"},
        ErrorCase{"+!g <- .print(x)[a].", 1, 8, "internal actions cannot have annotations"},
        ErrorCase{"+!g <- !.print(x).", 1, 9, "an internal action cannot be a goal"},
        ErrorCase{"!G.", 1, 2, "a variable cannot be an initial goal"},
        ErrorCase{"+!g <- \"unterminated.\n", 1, 8, "unterminated string"},
        ErrorCase{"/* never closed\n b.", 1, 1, "unterminated comment"}));

TEST(SyntaxErrors, format_is_file_line_column_then_the_line_and_a_caret) {
  const Diagnostic d = first_error("b(1).\n  +!g <- a b.\n");
  EXPECT_EQ(format_diagnostic(d),
            "bad.asl:2:12: error: expected ';' but found 'b'\n"
            "  +!g <- a b.\n"
            "           ^");
}

TEST(MalformedInput, binary_data_is_a_clean_error) {
  const std::string nul("b(1).\n\0\x01\x02", 9);
  const Diagnostic d = first_error(nul);
  EXPECT_EQ(d.line, 2u);
  EXPECT_NE(d.message.find("binary"), std::string::npos);
  const Diagnostic utf8 = first_error("b(1). \xff\xfe c.");
  EXPECT_NE(utf8.message.find("UTF-8"), std::string::npos);
  EXPECT_EQ(utf8.column, 7u);
  EXPECT_TRUE(parse_agent_text("b(\"caf\xc3\xa9\").", "ok.asl").ok()) << "valid UTF-8 is fine";
}

std::string nested(const std::string& open, const std::string& inner, const std::string& close,
                   int n) {
  std::string text;
  for (int i = 0; i < n; ++i) text += open;
  text += inner;
  for (int i = 0; i < n; ++i) text += close;
  return text;
}

TEST(MalformedInput, ten_thousand_levels_of_nesting_are_rejected_where_the_limit_is_passed) {
  for (const auto& [open, inner, close] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"f(", "a", ")"}, {"[", "1", "]"}, {"(", "1", ")"}}) {
    const std::string text = "b(" + nested(open, inner, close, 10000) + ").";
    const Diagnostic d = first_error(text);
    EXPECT_EQ(d.line, 1u);
    // b( is level 1, so the 2001st bracket is the last character of the 2000th opener.
    EXPECT_EQ(d.column, 2 + 2000 * open.size()) << open;
    EXPECT_NE(d.message.find("nested more than 2000"), std::string::npos);
    EXPECT_FALSE(parse_term(nested(open, inner, close, 10000)).ok());
  }
}

TEST(MalformedInput, nesting_at_the_limit_parses_and_lowers) {
  for (const auto& [open, inner, close] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"f(", "a", ")"}, {"[", "1", "]"}, {"(", "1", ")"}, {"g([", "1", "])"}}) {
    const int brackets = open == "g([" ? 2 : 1;
    const ParseResult<AgentProgram> result =
        parse_agent_text("b(" + nested(open, inner, close, 1999 / brackets) + ").", "deep.asl");
    EXPECT_TRUE(result.ok()) << open;
    EXPECT_TRUE(parse_term(nested(open, inner, close, 2000 / brackets)).ok()) << open;
    EXPECT_FALSE(parse_term(nested(open, inner, close, 2000 / brackets + 1)).ok()) << open;
  }
}

TEST(MalformedInput, long_operator_chains_are_bounded_too) {
  std::string chain = "X = 1";
  for (int i = 0; i < 50000; ++i) chain += "+1";
  const Diagnostic d = first_error("+!g <- " + chain + ".");
  EXPECT_NE(d.message.find("nested more than"), std::string::npos) << d.message;
  std::string ok_chain = "X = 1";
  for (int i = 0; i < 1000; ++i) ok_chain += " + 1";
  EXPECT_TRUE(parse_agent_text("+!g <- " + ok_chain + ".", "chain.asl").ok());
  std::string ands = "a";
  for (int i = 0; i < 1000; ++i) ands += " & a";
  EXPECT_TRUE(parse_agent_text("+!g : " + ands + " <- x.", "ands.asl").ok());
}

TEST(MalformedInput, a_ten_megabyte_file_parses) {
  std::string text;
  text.reserve(11u << 20);
  for (int i = 0; text.size() < (10u << 20); ++i) {
    text +=
        "price(item" + std::to_string(i) + ", " + std::to_string(i % 97) + ")[source(market)].\n";
    text += "+!buy(item" + std::to_string(i) + ", P) : price(item" + std::to_string(i) +
            ", Q) & Q < P <- .print(\"buying\", Q); !pay(Q); +bought(item" + std::to_string(i) +
            ").\n";
  }
  const ParseResult<AgentProgram> result = parse_agent_text(text, "big.asl");
  ASSERT_TRUE(result.ok());
  EXPECT_GT(result.value->plans.size(), 50000u);
  EXPECT_EQ(result.value->plans.size(), result.value->beliefs.size());
}

TEST(MalformedInput, random_garbage_never_throws) {
  std::uint32_t seed = 12345;
  const std::string alphabet = "ab XY_(){}[]<>-+!?@:;.,|&\"'/*\n~=\\01";
  for (int round = 0; round < 2000; ++round) {
    std::string text;
    const int length = static_cast<int>(seed % 60);
    for (int i = 0; i < length; ++i) {
      seed = seed * 1103515245u + 12345u;
      text += alphabet[(seed >> 16) % alphabet.size()];
    }
    seed = seed * 1103515245u + 12345u;
    EXPECT_NO_THROW({
      parse_agent_text(text, "fuzz.asl");
      parse_term(text);
      parse_plan(text);
    }) << text;
  }
}

}  // namespace
}  // namespace teamd
