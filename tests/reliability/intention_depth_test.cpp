// Issue 14, defect 3: an intention at max_intention_depth whose goal has a -!g[error(E)]
// plan. The failure plan runs (the failed goals above g are dropped first: they could never
// resume) and the intention goes on below g, as in Jason, which has no depth limit; before the
// fix the failure plan was pushed on the full intention, failed with intention_too_deep
// again, for ever, printing nothing.
#include <gtest/gtest.h>

#include "mas_fixture.h"

namespace teamd::reliability {
namespace {

TEST(IntentionDepth, a_failure_plan_handles_intention_too_deep_and_the_intention_goes_on) {
  AgentSettings settings;
  settings.max_intention_depth = 1000;
  const MasRun run =
      run_agents({{"deep",
                   "!start.\n"
                   "+!start <- !down(0); .print(\"after down\").\n"
                   "+!down(N) <- !down(N + 1); X = N.\n"  // not a tail call: each level stays
                   "-!down(N)[error(E), error_msg(M)] <- .print(\"handled at \", N, \": \", E, \": "
                   "\", M).\n"}},
                 test_options(settings, 20));
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(
      run.has("handled at 998: intention_too_deep: more than 1000 nested goals in one intention"))
      << run.text();
  EXPECT_TRUE(run.has("after down")) << run.text();
  EXPECT_EQ(run.lines.size(), 2u) << run.text();
}

TEST(IntentionDepth, a_failure_plan_that_recurses_itself_ends_too) {
  AgentSettings settings;
  settings.max_intention_depth = 200;
  const MasRun run = run_agents({{"deep",
                                  "!start.\n"
                                  "+!start <- !down(0); .print(\"after down\").\n"
                                  "+!down(N) <- !down(N + 1); X = N.\n"
                                  "-!down(N) <- !again(N).\n"
                                  "+!again(N) <- !again(N + 1); Y = N.\n"
                                  "-!start[error(E)] <- .print(\"start failed: \", E).\n"}},
                                test_options(settings, 20));
  EXPECT_EQ(run.status, 0) << run.text();
  // Every failure plan hits the limit in turn, down to the bottom; then !start's handles it.
  EXPECT_TRUE(run.has("start failed: intention_too_deep")) << run.text();
}

}  // namespace
}  // namespace teamd::reliability
