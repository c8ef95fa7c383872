// The one clock of a MAS: mission time, real or scaled by --speed.
#include "util/clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "agent_fixture.h"

namespace teamd {
namespace {

using namespace std::chrono_literals;

TEST(Clock, MissionTimeRunsSpeedTimesFasterThanRealTime) {
  const Clock clock(10);
  const auto start = Clock::real_clock::now();
  std::this_thread::sleep_for(30ms);
  const double real_ms =
      std::chrono::duration<double, std::milli>(Clock::real_clock::now() - start).count();
  const double mission_ms = clock.now_ms();
  EXPECT_GE(mission_ms, 10 * 30.0 * 0.9);
  EXPECT_LE(mission_ms, 10 * (real_ms + 5));
}

TEST(Clock, AMissionDurationTakesItsRealDurationDividedBySpeed) {
  const Clock clock(10);
  EXPECT_EQ(clock.speed(), 10);
  EXPECT_EQ(std::chrono::duration_cast<std::chrono::milliseconds>(clock.real_duration(1000)),
            100ms);
  EXPECT_EQ(clock.real_duration(-5), Clock::real_clock::duration::zero());
  EXPECT_EQ(clock.real_deadline(1000) - clock.real_deadline(0), clock.real_duration(1000));
}

TEST(Clock, ANonPositiveSpeedMeansRealTime) {
  EXPECT_EQ(Clock(0).speed(), 1);
  EXPECT_EQ(Clock(-3).speed(), 1);
  EXPECT_EQ(std::chrono::duration_cast<std::chrono::milliseconds>(Clock().real_duration(250)),
            250ms);
}

TEST(Clock, AtSpeedTenAOneSecondWaitTakesAboutATenthOfASecond) {
  testing::RunOptions options;
  options.runtime.speed = 10;
  const auto start = std::chrono::steady_clock::now();
  auto run = testing::run_program(R"(
    !w.
    +!w <- .wait(1000); .print(waited).
  )",
                                  options);
  const double real_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.lines_of("ag"), (std::vector<std::string>{"waited"}));
  EXPECT_GE(real_ms, 90);
  EXPECT_LT(real_ms, 600);
}

TEST(Clock, TheAgentsSeeMissionTime) {
  testing::RunOptions options;
  options.runtime.speed = 20;
  options.setup = [](Runtime& runtime) {
    runtime.internal_actions().add("test.now", [](IaCall& call) {
      return call.unify_arg(0, Term::number(call.agent().clock().now_ms())) ? IaResult::success()
                                                                            : IaResult::fail();
    });
  };
  auto run = testing::run_program(R"(
    !w.
    +!w <- test.now(T0); .wait(2000); test.now(T1); if (T1 - T0 >= 2000 & T1 - T0 < 8000) { .print(ok) }.
  )",
                                  options);
  EXPECT_EQ(run.lines_of("ag"), (std::vector<std::string>{"ok"}));
}

}  // namespace
}  // namespace teamd
