// The queries family through the real agent, over a small belief base.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

constexpr std::string_view kBeliefs = "p(1). p(2). p(3). q(X) :- p(X) & X > 1.";

TEST(StdlibQueries, findall_setof_count_and_eval) {
  EXPECT_EQ(mismatched_cases(
                {
                    {R"(.findall(X, p(X), L); .print(L))", {"[1,2,3]"}},
                    {R"(.findall(X, q(X), L); .print(L))", {"[2,3]"}},
                    {R"(.findall(X-Y, p(X) & p(Y) & X < Y, L); .length(L, N); .print(N))", {"3"}},
                    {R"(.findall(X, p(X) & X > 5, L); .print(L))", {"[]"}},
                    {R"(.setof(X, .member(X, [c,a,b,a]), L); .print(L))", {"[a,b,c]"}},
                    {R"(.count(p(_), N); .count(q(_), M); .print(N, M))", {"32"}},
                    {R"(.eval(R, p(2)); .eval(S, p(9)); .print(R, S))", {"truefalse"}},
                    {R"(.findall(X, p(X), L); .print(X))", {"X<no-value>"}},
                    {R"(.findall(f(Y), .member(Y, [a,B]), L); B = z; .print(L))", {"[f(a),f(z)]"}},
                    {R"(.findall(X, 3, L))",
                     {"error wrong_arguments: Wrong argument for internal action 'findall': second "
                      "argument must be a formula"}},
                },
                kBeliefs),
            "");
}

}  // namespace
}  // namespace teamd::testing
