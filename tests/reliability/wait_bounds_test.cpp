// Issue 14, defect 8: .wait with a huge, infinite or NaN time. A huge wait waits (the real
// duration saturates instead of overflowing into the past, which made `.wait(1e13)` return
// at once); Infinity (1/0) and NaN (0/0) are errors of the step, as a timeout too.
#include <gtest/gtest.h>

#include <cmath>

#include "mas_fixture.h"
#include "util/clock.h"

namespace teamd::reliability {
namespace {

TEST(WaitBounds, a_huge_wait_waits) {
  const MasRun run = run_agents({{"sleeper",
                                  "!sleep. !stop.\n"
                                  "+!sleep <- .wait(1e13); .print(\"woke up\").\n"
                                  "+!stop <- .wait(300); .print(\"stopping\"); .stopMAS.\n"}},
                                test_options({}, 20));
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("stopping")) << run.text();
  EXPECT_FALSE(run.has("woke up")) << run.text();
}

TEST(WaitBounds, infinity_and_nan_are_errors) {
  const MasRun run =
      run_agents({{"sleeper",
                   "!a. !b. !c.\n"
                   "+!a <- .wait(1/0); .print(\"a waited\").\n"
                   "+!b <- .wait(0/0); .print(\"b waited\").\n"
                   "+!c <- .wait(never, 1/0); .print(\"c waited\").\n"
                   "-!a[error(E), error_msg(M)] <- .print(\"a: \", E, \": \", M).\n"
                   "-!b[error(E), error_msg(M)] <- .print(\"b: \", E, \": \", M).\n"
                   "-!c[error(E), error_msg(M)] <- .print(\"c: \", E, \": \", M).\n"}},
                 test_options({}, 20));
  EXPECT_EQ(run.status, 0) << run.text();
  for (const char* g : {"a", "b", "c"}) {
    EXPECT_TRUE(
        run.has(std::string(g) +
                ": wrong_arguments: .wait: the time must be a finite number of milliseconds"))
        << g << "\n"
        << run.text();
    EXPECT_FALSE(run.has(std::string(g) + " waited")) << run.text();
  }
}

TEST(WaitBounds, the_clock_saturates_instead_of_overflowing) {
  const Clock clock(1.0);
  EXPECT_GT(clock.real_duration(1e13), std::chrono::hours(24 * 365));
  EXPECT_GT(clock.real_duration(1e300), std::chrono::hours(24 * 365));
  EXPECT_EQ(clock.real_duration(-5), Clock::real_clock::duration::zero());
  EXPECT_EQ(clock.real_duration(std::nan("")), Clock::real_clock::duration::zero());
}

}  // namespace
}  // namespace teamd::reliability
