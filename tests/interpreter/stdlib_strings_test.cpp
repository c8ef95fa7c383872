// The strings family through the real agent.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

TEST(StdlibStrings, string_and_term2string_both_directions) {
  EXPECT_EQ(mismatched_cases({
                {R"(.string("a"); .print(yes))", {"yes"}},
                {R"(.string(a))", {"error ia_failed: "}},
                {R"(.term2string(f(X,"s",1.5), S); .print(S); .string(S))", {R"(f(X,"s",1.5))"}},
                {R"~(.term2string(T, "g(1,b)"); T = g(N, B); .print(N, B))~", {"1b"}},
                {R"(.term2string(T, "1 +"); .atom(T); .print(T))", {"1 +"}},
                {R"(.term2string(a, "a"); .print(same))", {"same"}},
                {R"(.term2string(a, "b"))", {"error ia_failed: "}},
                {R"(.term2string(a, b))", {"error internal_action: invalid case of term2string"}},
            }),
            "");
}

TEST(StdlibStrings, substring_searches_and_extracts) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.substring("b", "abcb"); .print(yes))", {"yes"}},
          {R"(.substring("z", "abcb"))", {"error ia_failed: "}},
          {R"(.findall(P, .substring("b", "abcb", P), L); .print(L))", {"[1,3]"}},
          {R"(.findall([P,E], .substring("bc", "abcbc", P, E), L); .print(L))", {"[[1,2],[3,4]]"}},
          {R"(.substring(S, "hello", 1, 3); .print(S))", {"el"}},
          {R"(.substring(S, "hello", 2); .print(S))", {"llo"}},
          {R"(.substring(S, "hello", 2, 9))", {"error unknown: "}},
          {R"(.substring(ell, hello); .print(atoms))", {"atoms"}},
      }),
      "");
}

TEST(StdlibStrings, case_conversion_and_regex_replace) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.lower_case("HeLLo", S); .upper_case(abc, T); .print(S, T))", {"helloABC"}},
          {R"(.replace("banana", "an", "AN", S); .print(S))", {"bANANa"}},
          {R"(.replace("a1b22", "[0-9]+", "#", S); .print(S))", {"a#b#"}},
          {R"~(.replace("ab", "(a)(b)", "$2$1", S); .print(S))~", {"ba"}},
          {R"(.replace("ab", a, "x", S))", {"error unknown: "}},
          // Patterns without metacharacters take the literal path; its results are Java's too.
          {R"(.replace("aaaa", "aa", "b", S); .print(S))", {"bb"}},
          {R"(.replace("aaa", "aa", "", S); .print(S))", {"a"}},
          // "\\$" is two backslashes and a dollar (Jason's strings keep \\): Java's "Illegal group
          // reference"; "\\n" is a backslash and a newline, which Java's replacement makes a
          // newline.
          {R"~(.replace("a-b", "-", "\\$", S); .print(S))~", {"error unknown: "}},
          {R"(.replace("a-b", "-", "\\n", S); .print(S))", {"a\nb"}},
          {R"(.replace("a.b", ".", "x", S); .print(S))", {"xxx"}},
          {R"(.delete("ri", "ring ring", S); .print(S))", {"ng ng"}},
          {R"(.puts("#{X} #{} #{a b} ##{_1}#{Y", S); .print(S))", {"X #{} #{a b} #_1#{Y"}},
      }),
      "");
}

}  // namespace
}  // namespace teamd::testing
