// .relevant_rules and .list_rules, with what Jason 3.3.2 prints for the same programs
// (tests/jason/rule_actions is the whole program, run against Jason's output).
#include <gtest/gtest.h>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using Lines = std::vector<std::string>;

TEST(StdlibRules, RelevantRulesGivesRuleTermsWithoutSources) {
  EXPECT_EQ(run_program(
                "x(V) :- V > 10.\nx(V) :- V < 30.\nx(3).\n!g.\n"
                "+!g <- .relevant_rules(x(_), L); .print(L); .relevant_rules(x(5), L2); .print(L2);"
                " .relevant_rules(nothing, N); .print(N).\n")
                .lines_of("ag"),
            (Lines{"[{ x(V) :- (V > 10) },{ x(V) :- (V < 30) }]",
                   "[{ x(V) :- (V > 10) },{ x(V) :- (V < 30) }]", "[]"}));
}

TEST(StdlibRules, AVariableGivesEveryRuleInJasonsKeyOrder) {
  EXPECT_EQ(run_program("x(V) :- V > 10.\na :- b & c.\nb.\np(X,Y) :- Y = X + 1.\n!g.\n"
                        "+!g <- .relevant_rules(_, All); .print(All).\n")
                .lines_of("ag"),
            (Lines{"[{ a :- (b & c) },{ p(X,Y) :- (Y = (X+1)) },{ x(V) :- (V > 10) }]"}));
}

TEST(StdlibRules, ASourceInThePatternMustBeTheRulesSource) {
  EXPECT_EQ(run_program("x(V) :- V > 10.\n!g.\n"
                        "+!g <- .relevant_rules(x(_)[source(self)], S); .print(S);"
                        " .relevant_rules(x(_)[source(bob)], B); .print(B).\n")
                .lines_of("ag"),
            (Lines{"[{ x(V) :- (V > 10) }]", "[]"}));
}

TEST(StdlibRules, ListRulesPrintsEachRuleWithItsAnnotations) {
  EXPECT_EQ(
      run_program("a :- b & c.\nb.\nx(V) :- V > 10.\n!g.\n+!g <- .list_rules.\n").lines_of("ag"),
      (Lines{"a[source(self)] :- (b & c)", "x(V)[source(self)] :- (V > 10)"}));
}

}  // namespace
}  // namespace teamd
