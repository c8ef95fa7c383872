// Annotated and negated variables (`X[a]`, `_[code_line(L)]`, `~X`) and variable
// triggers (`+!X`, `-!P[error(E)]`), with what Jason 3.3.2 prints for the same programs
// (tests/jason/l_avars is the whole program run against Jason).
#include <gtest/gtest.h>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::run_program;
using Lines = std::vector<std::string>;

Lines run_avars(const std::string& asl) { return run_program(asl).lines_of("ag"); }

TEST(AnnotatedVariables, UnifyWithALiteralWhoseAnnotationsIncludeTheirsAndBindItWithoutThem) {
  EXPECT_EQ(run_avars("!g.\n+!g <- X[x] = b(1)[x, y, z]; .print(X).\n"), Lines{"b(1)"});
  EXPECT_EQ(
      run_avars("!g.\n+!g <- _[code_line(L)] = l[code_line(7), code_src(\"f\")]; .print(L).\n"),
      Lines{"7"});
  EXPECT_EQ(run_avars("!g.\n+!g <- if (W[a] = p[b]) { .print(W) } else { .print(no) }.\n"),
            Lines{"no"});
  EXPECT_EQ(run_avars("!g.\n+!g <- V[A|R] = q(1)[m, n]; .print(V, \" \", A, \" \", R).\n"),
            Lines{"q(1) m [n]"});
}

TEST(AnnotatedVariables, SecondInAUnificationTheyTakeTheFirstsAnnotationsIntoTheirTail) {
  EXPECT_EQ(run_avars("!g.\n+!g <- L = l(1)[a,b]; L = N[H|T]; .print(N, \" \", H, \" \", T).\n"),
            Lines{"l(1) a [b]"});
  EXPECT_EQ(run_avars("!g.\n+!g <- if (p[a,b] = Y[a]) { .print(Y) } else { .print(no) }.\n"),
            Lines{"no"});
}

TEST(AnnotatedVariables, ABoundOneResolvesToItsValueWithTheAnnotationsAdded) {
  EXPECT_EQ(run_avars("!g.\n+!g <- Y = b(2); Z = Y[w]; .print(Z).\n"), Lines{"b(2)[w]"});
  EXPECT_EQ(run_avars("!g.\n+!g <- Y = b(2)[v]; Z = Y[w]; .print(Z).\n"), Lines{"b(2)[v,w]"});
  EXPECT_EQ(run_avars("!g.\n+!g <- U = f(1); Q = ~U[t]; .print(Q).\n"), Lines{"~f(1)[t]"});
}

TEST(AnnotatedVariables, ANegatedOneMatchesNegatedLiteralsOnlyAndTakesThemPositive) {
  EXPECT_EQ(run_avars("!g.\n+!g <- ~N = ~d(2); .print(N).\n"), Lines{"d(2)"});
  EXPECT_EQ(run_avars("!g.\n+!g <- if (~M = e) { .print(M) } else { .print(no) }.\n"), Lines{"no"});
}

TEST(AnnotatedVariables, InBeliefQueriesAndRules) {
  EXPECT_EQ(run_avars("c[src(a)].\n!g.\n+!g <- for (c[src(S)]) { .print(S) }.\n"), Lines{"a"});
  EXPECT_EQ(run_avars("line(L, P) :- _[code_line(L)] = P.\n!g.\n"
                      "+!g <- ?line(L, l[code_line(4)]); .print(L).\n"),
            Lines{"4"});
}

TEST(VariableTriggers, APlusGoalVariablePlanHandlesAnyGoalAndBindsTheWholeGoal) {
  EXPECT_EQ(run_avars("!g(1)[h].\n+!X[h] <- .print(X).\n"), Lines{"g(1)"});
  // X is the goal with its source annotation, so `X = other` does not hold (Jason).
  EXPECT_EQ(
      run_avars("!other.\n+!X : X = other <- .print(X).\n-!P[error(E)] <- .print(P, \" \", E).\n"),
      Lines{"other no_applicable"});
  EXPECT_EQ(run_avars("!other.\n+!X <- .print(X).\n"), Lines{"other[source(self)]"});
}

TEST(VariableTriggers, AreCandidatesInLibraryOrderWithThePlansOfTheEventsFunctor) {
  EXPECT_EQ(
      run_avars("!g.\n+!X : false <- .print(x1).\n+!g : false <- .print(g).\n+!X <- .print(x2).\n"),
      Lines{"x2"});
  EXPECT_EQ(run_avars("!g.\n+!X <- .print(x).\n+!g <- .print(g).\n"), Lines{"x"});
  EXPECT_EQ(run_avars("!g.\n+!g <- .print(g).\n+!X <- .print(x).\n"), Lines{"g"});
}

TEST(VariableTriggers, AMinusGoalVariablePlanHandlesEveryFailure) {
  EXPECT_EQ(run_avars("!start.\n+!start <- !fails(3); .print(after).\n+!fails(N) <- .fail.\n"
                      "-!P[error(E)] <- .print(P, \" \", E).\n"),
            (Lines{"fails(3) ia_failed", "after"}));
}

TEST(VariableTriggers, ABeliefVariablePlanSeesEveryAddition) {
  EXPECT_EQ(run_avars("!g.\n+!g <- +a(1); +b.\n+X[source(S)] <- .print(X, \" from \", S).\n"),
            (Lines{"a(1) from self", "b from self"}));
}

}  // namespace
}  // namespace teamd
