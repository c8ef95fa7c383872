// Communication: each performative's effect on the receiver (Jason's default kqml plans),
// synchronous asks with answers and timeouts, broadcast, unknown receivers, and an
// agent overriding the handling with its own +!kqml_received plans.
#include <gtest/gtest.h>

#include <fstream>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::AgentSource;
using testing::run_agents;
using Lines = std::vector<std::string>;

testing::RunResult alice_and_bob(const std::string& alice, const std::string& bob) {
  return run_agents({AgentSource{"alice", alice}, AgentSource{"bob", bob}});
}

TEST(Communication, TellAddsTheBeliefWithTheSendersSource) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, tell, fact(1)).\n",
                           "+fact(X)[source(S)] <- .print(X, \" from \", S).\n");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"1 from alice"}));
  EXPECT_TRUE(run.believes("bob", "fact(1)[source(alice)]"));
}

TEST(Communication, TellOfAListAddsEachGroundLiteral) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, tell, [a(1), a(2)]).\n", "");
  EXPECT_TRUE(run.believes("bob", "a(1)[source(alice)]"));
  EXPECT_TRUE(run.believes("bob", "a(2)[source(alice)]"));
}

TEST(Communication, UntellRemovesOnlyTheSendersSource) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, tell, fact(1)); .send(bob, tell, other(2)); .send(bob, untell, fact(1)).
    )",
                           R"(
      other(2).
      -fact(X)[source(S)] <- .print(forgot(X, S)).
    )");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"forgot(1,alice)"}));
  EXPECT_FALSE(run.believes("bob", "fact(1)[source(alice)]"));
  EXPECT_TRUE(run.believes("bob", "other(2)[source(alice),source(self)]"))
      << ::testing::PrintToString(run.beliefs("bob"));
}

TEST(Communication, AchieveStartsAGoalInANewIntentionOfTheReceiver) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, achieve, hello(1)).\n",
                           "+!hello(N)[source(S)] <- .print(hello(N, S)).\n");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"hello(1,alice)"}));
}

TEST(Communication, UnachieveDropsTheGoal) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, achieve, work); .wait(40); .send(bob, unachieve, work).
    )",
                           R"(
      +!work <- .print(started); .wait(300); .print(never).
    )");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"started"}));
}

TEST(Communication, ASynchronousAskOneGetsTheAnswerWithTheRepliersSource) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, askOne, value(X), A); .print(A);
             .send(bob, askOne, value(Y), value(Z)); .print(Z).
    )",
                           "value(42).\n");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"value(42)[source(bob)]", "42"}));
}

TEST(Communication, AnAskOneWithNoAnswerGivesFalse) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, askOne, value(X), A); .print(A).\n", "");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"false"}));
}

TEST(Communication, AnAskOneIsAnsweredByATestGoalPlan) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, askOne, price(X), price(P)); .print(P).\n",
                           "+?price(P) <- P = 12.\n");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"12"})) << run.output();
}

TEST(Communication, AnAskOneThatTimesOutGivesTimeout) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, askOne, slow(X), A, 40); .print(A).\n",
                           "+?slow(X) <- .wait(300); X = 1.\n");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"timeout"})) << run.output();
}

TEST(Communication, AnAskDoesNotBlockTheAskersOtherIntentions) {
  auto run = alice_and_bob(R"(
      !s.
      !other.
      +!s <- .send(bob, askOne, slow(X), slow(V)); .print(answer(V)).
      +!other <- .print(o1); .print(o2).
    )",
                           "+?slow(X) <- .wait(50); X = 1.\n");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"o1", "o2", "answer(1)"})) << run.output();
}

TEST(Communication, AskAllGetsEveryAnswer) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, askAll, v(X), L); .print(L); .send(bob, askAll, none(X), E); .print(E).
    )",
                           "v(1). v(2). v(3).\n");
  EXPECT_EQ(run.lines_of("alice"),
            (Lines{"[v(1)[source(bob)],v(2)[source(bob)],v(3)[source(bob)]]", "[]"}));
}

TEST(Communication, AnAsynchronousAskOneAnswerBecomesABelief) {
  auto run = alice_and_bob(
      "!s.\n+!s <- .send(bob, askOne, value(X)).\n+value(V)[source(S)] <- .print(V, S).\n",
      "value(5).\n");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"5bob"}));
}

TEST(Communication, TellHowGivesTheReceiverAPlan) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, tellHow, "+!greet <- .print(hi)."); .send(bob, achieve, greet).
    )",
                           "");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"hi"})) << run.output();
}

TEST(Communication, UntellHowTakesThePlanAway) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, tellHow, "@g1 +!greet <- .print(hi).");
             .send(bob, untellHow, "@g1");
             .send(bob, achieve, greet).
    )",
                           "");
  EXPECT_TRUE(run.lines_of("bob").size() >= 1) << run.output();
  EXPECT_FALSE(run.printed("[bob] hi"));
  EXPECT_TRUE(run.printed_containing("no relevant plan: +!greet[source(alice)]")) << run.output();
}

TEST(Communication, AskHowBringsBackTheReceiversPlans) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(bob, askHow, {+!greet}); .wait(60); !greet.
    )",
                           "+!greet <- .print(hello_from_a_borrowed_plan).\n");
  EXPECT_EQ(run.lines_of("alice"), (Lines{"hello_from_a_borrowed_plan"})) << run.output();
}

TEST(Communication, BroadcastReachesEveryOtherAgent) {
  auto run = run_agents(
      {AgentSource{"alice", "!s.\n+!s <- .broadcast(tell, news).\n+news <- .print(self_got_it).\n"},
       AgentSource{"bob", "+news[source(S)] <- .print(S).\n"},
       AgentSource{"carol", "+news[source(S)] <- .print(S).\n"}});
  EXPECT_EQ(run.lines_of("bob"), (Lines{"alice"}));
  EXPECT_EQ(run.lines_of("carol"), (Lines{"alice"}));
  EXPECT_TRUE(run.lines_of("alice").empty());
}

TEST(Communication, SendingToAnUnknownAgentFailsWithReceiverNotFound) {
  auto run = alice_and_bob(R"(
      !s.
      +!s <- .send(nobody, tell, x).
      -!s[error(E), error_msg(M)] <- .print(E); .print(M).
    )",
                           "");
  const Lines lines = run.lines_of("alice");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "receiver_not_found");
  EXPECT_EQ(lines[1].rfind("Receiver 'nobody' does not exist! Could not send <mid", 0), 0u)
      << lines[1];
  EXPECT_NE(lines[1].find(",alice,tell,nobody,x>"), std::string::npos) << lines[1];
}

TEST(Communication, AnAgentsOwnKqmlReceivedPlanOverridesThePerformative) {
  auto run = alice_and_bob("!s.\n+!s <- .send(bob, tell, fact(1)); .send(bob, achieve, go).\n",
                           R"(
      +!kqml_received(S, tell, C, _) <- .print(custom(S, C)).
      +!go[source(S)] <- .print(go_from(S)).
    )");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"custom(alice,fact(1))", "go_from(alice)"}))
      << run.output();
  EXPECT_FALSE(run.believes("bob", "fact(1)[source(alice)]"));
}

TEST(Communication, MessagesAreHandledOnePerCycleInArrivalOrder) {
  auto run = alice_and_bob(
      "!s.\n+!s <- .send(bob, achieve, n(1)); .send(bob, achieve, n(2)); .send(bob, achieve, "
      "n(3)).\n",
      "+!n(X) <- .print(X).\n");
  EXPECT_EQ(run.lines_of("bob"), (Lines{"1", "2", "3"}));
}

TEST(Communication, ALongExchangeOfMessagesRunsInConstantMemory) {
#ifdef TEAMD_UNDER_ASAN
  GTEST_SKIP()
      << "AddressSanitizer's quarantine keeps freed memory: resident size says nothing here";
#endif
  auto samples = std::make_shared<std::vector<double>>();
  testing::RunOptions options;
  options.runtime.max_time_s = 60;
  options.setup = [samples](Runtime& runtime) {
    runtime.internal_actions().add("test.sample", [samples](IaCall&) {
      samples->push_back(testing::resident_bytes());
      return IaResult::success();
    });
  };
  auto run = run_agents(
      {AgentSource{"ping",
                   "other(pong).\n!serve.\n+!serve <- .send(pong, achieve, ball(200000)).\n"
                   "+!ball(0) <- .print(done).\n"
                   "+!ball(N) : N mod 50000 == 0 & other(O) <- test.sample; .send(O, achieve, "
                   "ball(N - 1)).\n"
                   "+!ball(N) : other(O) <- .send(O, achieve, ball(N - 1)).\n"},
       AgentSource{"pong",
                   "other(ping).\n"
                   "+!ball(0) <- .print(done).\n"
                   "+!ball(N) : N mod 50000 == 0 & other(O) <- test.sample; .send(O, achieve, "
                   "ball(N - 1)).\n"
                   "+!ball(N) : other(O) <- .send(O, achieve, ball(N - 1)).\n"}},
      options);
  EXPECT_EQ(run.lines(), (Lines{"[pong] done"}));
  ASSERT_EQ(samples->size(), 4u);
  // 150,000 messages between the first and the last sample.
  if (samples->front() > 0) {
    EXPECT_LT(samples->back() - samples->front(), 3.0 * 1024 * 1024);
  }
}

}  // namespace
}  // namespace teamd
