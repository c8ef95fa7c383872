// The hand-written token parsers (syntax/tokens.h) at their edges: keyword boundaries,
// dotted and quoted atoms, incomplete fractions and exponents, string escapes, operator
// tokens that are prefixes of others, comments between tokens, and error positions; and
// texts whose syntax trees outgrow one block of the parse arena.
#include <gtest/gtest.h>

#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string token_printed(std::string_view text) {
  const ParseResult<Term> result = parse_term(text);
  if (!result.ok()) return "ERROR";
  return to_string(*result.value);
}

// "column: message" of the first diagnostic of parse_term.
std::string token_error_of(std::string_view text) {
  const ParseResult<Term> result = parse_term(text);
  if (result.diagnostics.empty()) return "no error";
  const Diagnostic& d = result.diagnostics.front();
  return std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message;
}

TEST(Tokens, keywords_are_whole_words_only) {
  EXPECT_EQ(token_printed("note(format, iffy, elsewhere, modx, divide, whiles)"),
            "note(format,iffy,elsewhere,modx,divide,whiles)");
  EXPECT_EQ(token_printed("not.x"), "not (.x)") << "'not' then the atom .x";
  EXPECT_EQ(token_printed("x div y mod z"), "((x div y) mod z)");
  EXPECT_EQ(token_error_of("x divy"), "1:3: expected the end of the text but found 'divy'");
}

TEST(Tokens, atoms_may_be_dotted_or_quoted) {
  EXPECT_EQ(token_printed("a.b.c(lib.act, .print)"), "a.b.c(lib.act,.print)");
  EXPECT_EQ(token_printed("'two\nlines'"), "'two\nlines'");
  EXPECT_EQ(token_error_of("f(a.)"), "1:4: expected ')' but found '.'");
  EXPECT_EQ(token_error_of("'it''s'"), "1:5: expected the end of the text but found '''");
}

TEST(Tokens, variables_start_upper_case_or_with_an_underscore) {
  EXPECT_EQ(token_printed("_Under + _ + X1_y"), "((_Under+_1)+X1_y)");
}

TEST(Tokens, numbers_take_a_fraction_or_exponent_only_when_complete) {
  EXPECT_EQ(token_printed("[1.5, 2e3, 3E-2, 4e+1, 007]"), "[1.5,2000,0.03,40,7]");
  EXPECT_EQ(token_error_of("[1., 2]"), "1:3: expected ']' but found '.'");
  EXPECT_EQ(token_error_of("1.5e"), "1:4: expected the end of the text but found 'e'");
  EXPECT_EQ(token_error_of("f(1e+, 2)"), "1:4: expected ')' but found 'e'");
  EXPECT_EQ(token_error_of("X = 1.e5"), "1:6: expected the end of the text but found '.e5'");
}

TEST(Tokens, strings_unescape_and_report_bad_escapes_where_they_are) {
  // As Jason: only \n and \" are replaced; \t, \\ and octal escapes stay as written.
  EXPECT_EQ(token_printed("\"tab\\tquote\\\"end\\\\\""), "\"tab\\tquote\"end\\\\\"");
  EXPECT_EQ(token_printed("\"nl\\nend\""), "\"nl\nend\"");
  EXPECT_EQ(token_printed("\"bsn\\\\nend\""), "\"bsn\\\nend\"");
  EXPECT_EQ(token_printed("\"oct\\101\\7\\3777\""), "\"oct\\101\\7\\3777\"");
  EXPECT_EQ(token_printed("\"caf\xc3\xa9\""), "\"caf\xc3\xa9\"");
  EXPECT_EQ(token_error_of("\"bad \\q escape\""),
            "1:7: expected an escape sequence (\\n \\t \\\" \\\\ ...) but found 'q'");
  EXPECT_EQ(token_error_of("\"unterminated"), "1:1: unterminated string");
}

TEST(Tokens, operators_that_prefix_others_are_told_apart) {
  EXPECT_EQ(token_printed("X =.. Y"), "(X =.. Y)");
  EXPECT_EQ(token_printed("X \\== Y"), "(X \\== Y)");
  EXPECT_EQ(token_printed("X == Y"), "(X == Y)");
  EXPECT_EQ(token_printed("X <= Y & X >= 1"), "((X <= Y) & (X >= 1))");
  EXPECT_EQ(token_printed("X < -1"), "(X < -1)");
  EXPECT_EQ(token_printed("2 ** 3 * 4"), "((2**3)*4)");
  EXPECT_EQ(token_printed("a | b & c"), "(a | (b & c))");
  // '|&|' and '|||' are fork operators of plan bodies, never 'or'.
  EXPECT_EQ(token_error_of("a |&| b"), "1:3: expected the end of the text but found '|'");
  EXPECT_EQ(token_error_of("a ||| b"), "1:3: expected the end of the text but found '|'");
}

TEST(Tokens, comments_and_blanks_separate_tokens) {
  EXPECT_EQ(token_printed("a /* c */ + // line\n b"), "(a+b)");
  EXPECT_EQ(token_printed("f(\n\t1 ,/**/2\r\n)"), "f(1,2)");
  EXPECT_EQ(token_error_of("a /* c */ + // line"),
            "1:20: expected a term but found the end of the input");
}

TEST(Tokens, plan_bodies_still_split_on_arrows_and_forks) {
  const ParseResult<AgentProgram> result =
      parse_agent_text("+!g : X < -1 <- a |&| b; c ||| d; X = 1 div 2.", "t.asl");
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result.value->plans.size(), 1u);
  EXPECT_EQ(to_string(result.value->plans[0]->context), "(X < -1)");
  EXPECT_EQ(result.value->plans[0]->body->size(), 3u);
}

// Escaped strings are copied into the parse arena, and each component's tree reuses the
// arena of the one before: values must survive long strings, many components and large
// bodies (the arena's blocks are 32 KB).
TEST(Tokens, trees_larger_than_an_arena_block_keep_their_values) {
  std::string value;
  std::string literal = "\"";
  for (int i = 0; i < 4000; ++i) {
    value += "chunk " + std::to_string(i) + "\n";
    literal += "chunk " + std::to_string(i) + "\\n";
  }
  literal += "\"";
  const ParseResult<Term> term = parse_term(literal);
  ASSERT_TRUE(term.ok());
  EXPECT_EQ(term.value->string_value(), value);

  std::string agent;
  for (int i = 0; i < 300; ++i)
    agent += "+!g" + std::to_string(i) + " <- .print(\"n\\n" + std::to_string(i) + "\"); !h(" +
             std::to_string(i) + ").\n";
  agent += "+!big <- ";
  for (int i = 0; i < 3000; ++i)
    agent += "!s(" + std::to_string(i) + ", \"v\\n" + std::to_string(i) + "\"); ";
  agent += "!last.\n";
  const ParseResult<AgentProgram> program = parse_agent_text(agent, "big.asl");
  ASSERT_TRUE(program.ok());
  ASSERT_EQ(program.value->plans.size(), 301u);
  EXPECT_EQ(to_string(program.value->plans[299]->body->front().term), ".print(\"n\n299\")");
  const Body& big = *program.value->plans[300]->body;
  ASSERT_EQ(big.size(), 3001u);
  EXPECT_EQ(to_string(big[2999].term), "s(2999,\"v\n2999\")");
  EXPECT_EQ(big[3000].pos.line, 301u);
}

}  // namespace
}  // namespace teamd
