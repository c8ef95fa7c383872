// The internal actions behind teamd's test harness (testing/test_assert.asl): assertion
// checks and messages, and how a test's run ends, recorded for `teamd test`.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace teamd {

class IaRegistry;

// What one test's agent reported. Written on the agent's thread, read after the run.
struct TestRecord {
  enum class End { none, passed, failed };
  std::mutex mutex;
  int assertions = 0;  // assertions that held
  End end = End::none;
  std::string message;  // why it failed
  std::string file;     // where (the failed assertion's call, or the failed step)
  std::uint32_t line = 0;
  std::function<void()> stop;  // ends the test's run (called once, at the first end)
};

// teamd_test.check(assert_...(...)), teamd_test.passed(A), teamd_test.failed(A),
// teamd_test.finished and teamd_test.plan_failed(Error, Annotations).
void register_test_actions(IaRegistry& registry, TestRecord& record);

}  // namespace teamd
