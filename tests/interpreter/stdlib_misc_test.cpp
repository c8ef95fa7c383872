// The misc family through the real agent.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

TEST(StdlibMisc, names_version_and_fail) {
  EXPECT_EQ(mismatched_cases({
                {R"(.my_name(N); .print(N))", {"bob"}},
                {R"(.all_names(L); .print(L))", {"[bob,alice]"}},
                {R"(.version(V); .string(V); .print(V))", {"3.3.2"}},
                {R"(.fail)", {"error ia_failed: "}},
                {R"(.fail(error_msg("boom"), x))", {"error internal_action: boom"}},
                {R"(.fail(x))", {"error internal_action: fail"}},
            }),
            "");
}

TEST(StdlibMisc, fail_arguments_become_annotations_of_the_failure_event) {
  const auto lines = lines_printed_by(
      "!t.\n"
      "+!t <- .fail(reason(blocked), error_msg(\"no way\")).\n"
      "-!t[reason(R), error(E), error_msg(M)] <- .print(R, \" \", E, \" \", M).\n");
  EXPECT_EQ(lines, std::vector<std::string>{"blocked internal_action no way"});
}

TEST(StdlibMisc, random_numbers_and_seeds) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.random(X); if (X >= 0 & X < 1) { .print(ok) })", {"ok"}},
          {R"(.findall(X, .random(X, 3), L); .length(L, N); .print(N))", {"3"}},
          {R"(.random([a], X); .print(X))", {"a"}},
          {R"(.random([], X))", {"error ia_failed: "}},
          {R"(.random(1))",
           {"error wrong_arguments: Wrong argument for internal action 'random': first argument "
            "must be a variable."}},
          {R"(.set_random_seed(5); .random(A); .set_random_seed(5); .random(B); if (A == B) { .print(same) })",
           {"same"}},
      }),
      "");
}

TEST(StdlibMisc, clock_actions_bind_numbers) {
  EXPECT_EQ(mismatched_cases({
                {R"(.date(Y, M, D); .time(H, Min, S, Ms); .nano_time(T);
          if (Y > 2000 & M >= 1 & M <= 12 & D >= 1 & H >= 0 & H < 24 & Ms < 1000 & T >= 0) { .print(ok) })",
                 {"ok"}},
            }),
            "");
}

}  // namespace
}  // namespace teamd::testing
