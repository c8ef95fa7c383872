// The introspection API (include/teamd/inspection.h) on a running MAS: the MAS view's
// counters, mind snapshots taken between cycles, the history ring, pause / step / resume.
#include <gtest/gtest.h>
#include <teamd/inspection.h>

#include <algorithm>

#include "inspected_mas.h"

namespace teamd {
namespace {

using testing::eventually;
using testing::InspectedMas;
using Agents = std::vector<testing::InspectedAgentSource>;

const inspect::AgentSummary* summary_of(const inspect::MasSnapshot& mas, const std::string& name) {
  for (const auto& a : mas.agents)
    if (a.name == name) return &a;
  return nullptr;
}

// Two agents passing a counter back and forth, slowly enough to watch.
const std::vector<testing::InspectedAgentSource> ping_pong = {
    {"ping",
     "count(0).\n!go.\n+!go <- .send(pong, tell, hit(1)).\n"
     "+hit(N)[source(pong)] : count(C) <- -+count(C+1); .wait(2); .send(pong, tell, hit(N+1)).\n"},
    {"pong", "+hit(N)[source(ping)] <- .send(ping, tell, hit(N+1)).\n"},
};

TEST(Inspection, TheMasViewCountsCyclesAndMessagesPerAgent) {
  InspectedMas mas(ping_pong);
  mas.start();
  ASSERT_TRUE(eventually([&] {
    auto s = mas.inspection->mas();
    auto* ping = summary_of(s, "ping");
    auto* pong = summary_of(s, "pong");
    return ping && pong && ping->messages_out >= 5 && pong->messages_in >= 5 &&
           pong->messages_out >= 5 && ping->cycles > 5;
  }));
  auto s = mas.inspection->mas();
  EXPECT_EQ(s.agents.size(), 2u);
  EXPECT_FALSE(s.paused);
  EXPECT_GT(s.mission_ms, 0);
}

TEST(Inspection, AMindSnapshotHasBeliefsWithSourcesIntentionsAndPlans) {
  InspectedMas mas(Agents{{"ag",
                           "likes(tea)[source(bob)].\nsize(3).\n!g(7).\n"
                           "@wait +!g(X) : size(S) <- Y = X + S; .wait(100000); .print(Y).\n"}});
  mas.start();
  std::optional<inspect::MindSnapshot> mind;
  ASSERT_TRUE(eventually([&] {
    mind = mas.mind("ag", {.plans = true});
    return mind && !mind->intentions.empty() && mind->intentions[0].state == "waiting_timer";
  }));
  auto likes = std::find_if(mind->beliefs.begin(), mind->beliefs.end(),
                            [](auto& b) { return b.key == "likes/1"; });
  ASSERT_NE(likes, mind->beliefs.end());
  EXPECT_EQ(likes->text, "likes(tea)[source(bob)]");
  EXPECT_EQ(likes->sources, std::vector<std::string>{"bob"});
  EXPECT_EQ(likes->args, std::vector<std::string>{"tea"});
  const inspect::IntentionView& intention = mind->intentions[0];
  ASSERT_EQ(intention.stack.size(), 1u);
  const inspect::MeansView& means = intention.stack[0];
  EXPECT_NE(means.label.find("wait"), std::string::npos) << means.label;
  EXPECT_EQ(means.trigger.substr(0, 6), "+!g(7)");
  EXPECT_EQ(means.step, ".wait(100000)");
  EXPECT_EQ(means.line, 4u);
  EXPECT_NE(means.file.find("ag.asl"), std::string::npos);
  EXPECT_NE(means.bindings.find("X=7"), std::string::npos) << means.bindings;
  EXPECT_NE(means.bindings.find("Y=10"), std::string::npos) << means.bindings;
  ASSERT_EQ(mind->plans.size(), 1u);
  EXPECT_EQ(mind->plans[0].line, 4u);
  EXPECT_NE(mind->plans[0].text.find("+!g(X)"), std::string::npos);
  EXPECT_EQ(mas.mind("nobody"), std::nullopt);
}

TEST(Inspection, PausedAgentsRunNoCycleStepRunsOneResumeGoesOn) {
  InspectedMas mas(Agents{{"ag", "n(0).\n!count.\n+!count : n(N) <- -+n(N+1); !count.\n"}});
  mas.inspection->pause();
  mas.start();
  auto cycles = [&] { return mas.mind("ag")->cycle; };
  const auto before = cycles();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(cycles(), before);  // paused from the start: not one cycle
  EXPECT_TRUE(mas.inspection->mas().paused);
  EXPECT_EQ(mas.inspection->mas().agents[0].state, "paused");
  mas.inspection->step();
  ASSERT_TRUE(eventually([&] { return cycles() == before + 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(cycles(), before + 1);  // exactly one
  mas.inspection->resume();
  ASSERT_TRUE(eventually([&] { return cycles() > before + 100; }));
  EXPECT_EQ(mas.finish(0), 0);
}

TEST(Inspection, OneAgentPausedTheOtherGoesOnAndItsMessagesWait) {
  InspectedMas mas(ping_pong);
  mas.inspection->pause("pong");
  mas.start();
  ASSERT_TRUE(eventually([&] { return mas.mind("pong")->mailbox == 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  auto s = mas.inspection->mas();
  EXPECT_EQ(summary_of(s, "pong")->state, "paused");
  EXPECT_FALSE(s.paused);
  EXPECT_EQ(summary_of(s, "pong")->messages_out, 0u);
  mas.inspection->step("pong");  // takes the message and answers it
  ASSERT_TRUE(
      eventually([&] { return summary_of(mas.inspection->mas(), "pong")->messages_out >= 1; }));
  mas.inspection->resume("pong");
  ASSERT_TRUE(
      eventually([&] { return summary_of(mas.inspection->mas(), "pong")->messages_out >= 5; }));
}

TEST(Inspection, APausedMasDoesNotEndAsIdle) {
  RuntimeOptions options;
  options.exit_when_idle = true;
  InspectedMas mas(Agents{{"ag", "!g.\n+!g <- .print(hi).\n"}}, options);
  mas.inspection->pause();
  mas.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(mas.runtime->stopping());
  mas.inspection->resume();
  ASSERT_TRUE(eventually([&] { return mas.runtime->stopping(); }));
  mas.thread.join();
  EXPECT_EQ(mas.exit_code, 0);
}

TEST(Inspection, AWatchedAgentKeepsItsLastCyclesOnly) {
  Inspection::Options o;
  InspectedMas mas(
      Agents{{"ag", "n(0).\n!count.\n+!count : n(N) & N < 500 <- -+n(N+1); !count.\n+!count.\n"}});
  mas.inspection->watch("ag", true);
  mas.start();
  ASSERT_TRUE(eventually([&] { return mas.runtime->stopping(); }));
  auto history = mas.inspection->history("ag");
  ASSERT_EQ(history.size(), 50u);
  for (std::size_t i = 1; i < history.size(); ++i)
    EXPECT_EQ(history[i].cycle, history[i - 1].cycle + 1);
  auto n = std::find_if(history.back().beliefs.begin(), history.back().beliefs.end(),
                        [](auto& b) { return b.key == "n/1"; });
  ASSERT_NE(n, history.back().beliefs.end());
  EXPECT_EQ(n->args[0], "500");
  mas.inspection->watch("ag", false);
  EXPECT_TRUE(mas.inspection->history("ag").empty());
}

}  // namespace
}  // namespace teamd
