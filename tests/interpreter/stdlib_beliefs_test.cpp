// The beliefs family through the real agent.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

TEST(StdlibBeliefs, asserta_assertz_abolish_and_belief) {
  EXPECT_EQ(
      mismatched_cases(
          {
              {R"(.asserta(b(1)); .asserta(b(2)); .findall(X, b(X), L); .print(L))", {"[2,1]"}},
              {R"(.assertz(b(1)); .assertz(b(2)); .findall(X, b(X), L); .print(L))", {"[1,2]"}},
              {R"(.asserta(c(1)); .belief(c(1)[source(S)]); .print(S))", {"self"}},
              {R"(.asserta(b(1)); .asserta(b(2)); .abolish(b(_)); .count(b(_), N); .print(N))",
               {"0"}},
              {R"(.asserta(b(1)); .asserta(b(2)); .abolish(b(2)); .findall(X, b(X), L); .print(L))",
               {"[1]"}},
              {R"(.findall(X, .belief(k(X)), L); .print(L))", {"[1,2]"}},
              {R"(.belief(k(3)))", {"error ia_failed: "}},
              {R"(.asserta(X))",
               {"error wrong_arguments: Wrong argument for internal action 'asserta': first "
                "argument must be a ground literal (or rule)."}},
          },
          "k(1). k(2)."),
      "");
}

TEST(StdlibBeliefs, assert_generates_external_events) {
  const auto lines = lines_printed_by(
      "!t.\n"
      "+!t <- .asserta(b(1)).\n"
      "+b(X)[source(S)] <- .print(\"added \", X, \" from \", S).\n");
  EXPECT_EQ(lines, std::vector<std::string>{"added 1 from self"});
}

TEST(StdlibBeliefs, annotation_rewrites) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.add_annot(p(1), x, R); .print(R))", {"p(1)[x]"}},
          {R"(.add_annot(p[z], source(self), R); .add_annot(R, a, S); .print(S))",
           {"p[a,source(self),z]"}},
          {R"(.add_annot([a, b[y], 3], x, R); .print(R))", {"[a[x],b[x,y],3]"}},
          {R"(.remove_source_annot(p[source(a), x], R); .print(R))", {"p[x]"}},
          {R"(.remove_source_annot([p[source(a)], q], R); .print(R))", {"[p,q]"}},
          {R"(.add_nested_source(p[source(a)], b, R); .print(R))", {"p[source(b)[source(a)]]"}},
          {R"(.add_nested_source([q, r[x]], b, R); .print(R))", {"[q[source(b)],r[source(b),x]]"}},
          {R"(.perceive; .print(ok))", {"ok"}},
      }),
      "");
}

}  // namespace
}  // namespace teamd::testing
