// Agents on two workers using the parts of the standard library that share process-wide
// state (regex replacement, the string family, .puts) at the same time; the TSan phase of
// CI runs this suite, so a race there fails it.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "mas_fixture.h"

namespace teamd::reliability {
namespace {

constexpr const char* kStringWorker = R"(
!go(0).
+!go(N) : N < 30
   <- .replace("tok-12-and-345", "[0-9]+", "#", S);
      .delete("an", S, T);
      .replace(T, "(d)-", "$1+", V);
      .puts("#{V}!", U);
      -+last(U);
      !go(N+1).
+!go(N) <- ?last(U); .print(U, " ", N).
)";

TEST(SharedStdlib, RegexAndStringActionsFromManyAgentsOnTwoWorkersAgree) {
  std::vector<std::pair<std::string, std::string>> agents;
  for (int i = 0; i < 40; ++i) agents.emplace_back("worker" + std::to_string(i), kStringWorker);
  const MasRun run = run_agents(agents);
  EXPECT_EQ(run.status, 0);
  ASSERT_EQ(run.lines.size(), agents.size()) << run.text();
  for (const std::string& line : run.lines)
    EXPECT_NE(line.find("tok-#-d+#! 30"), std::string::npos) << line;
}

}  // namespace
}  // namespace teamd::reliability
