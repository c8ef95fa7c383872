// Agents on several hosts of one process joined by a LocalBus: every performative, answers,
// .broadcast, .all_names, .kill_agent, teamd.create_agent_at and .stopMAS across hosts, order
// per sender, and a host cut off making its agents lost (member_lost) for the others.
#include <filesystem>
#include <fstream>

#include "host_fixture.h"

namespace teamd::transport_testing {
namespace {

TEST(Envelope, RoundTripsEveryFieldWithAnyBytes) {
  Envelope e;
  e.kind = Envelope::Kind::stop_mas;
  e.from_host = "pi2";
  e.to_host = "laptop";
  e.sender = "doctor1";
  e.receiver = "rescuer";
  e.performative = "tell";
  e.content = std::string("a:b\n12:\0x", 10);
  e.message_id = "mid7";
  e.in_reply_to = "samid3";
  e.status = 3;
  e.deadline_ms = 1500;
  auto back = decode(encode(e));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->kind, e.kind);
  EXPECT_EQ(back->from_host, "pi2");
  EXPECT_EQ(back->content, e.content);
  EXPECT_EQ(back->in_reply_to, "samid3");
  EXPECT_EQ(back->status, 3);
  EXPECT_EQ(back->deadline_ms, 1500);
}

TEST(Envelope, GarbageIsNoEnvelope) {
  EXPECT_FALSE(decode(""));
  EXPECT_FALSE(decode("1"));
  EXPECT_FALSE(decode("11:0"));
  EXPECT_FALSE(decode("99999999999:x"));
  std::string good = encode(Envelope{});
  EXPECT_TRUE(decode(good));
  EXPECT_FALSE(decode(good + "x"));
  EXPECT_FALSE(decode(good.substr(0, good.size() - 1)));
}

TEST(RemoteAgents, TellAchieveAndAnswersCrossHostsAndStopMasEndsEveryHostWithItsStatus) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent(
      "alice",
      "!go.\n+!go <- .send(bob, tell, hello(\"x y\", [1,2.5], f(z))); .send(bob, achieve, reply).\n"
      "+hi[source(S)] <- .print(hi_from(S)); .stopMAS(0, 3).\n");
  b.agent("bob",
          "+hello(A, B, C)[source(S)] <- .print(hello(A, B, S)).\n+!reply[source(S)] <- .send(S, "
          "tell, hi).\n");
  run_hosts({&a, &b});
  EXPECT_EQ(a.status, 3) << a.dump();
  EXPECT_EQ(b.status, 3) << b.dump();
  EXPECT_TRUE(b.printed("[bob] hello(\"x y\",[1,2.5],alice)")) << b.dump();
  EXPECT_TRUE(a.printed("[alice] hi_from(bob)")) << a.dump();
}

TEST(RemoteAgents, AskOneAndAskAllAreAnsweredFromAnotherHost) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent("alice",
          "!go.\n+!go <- .send(bob, askOne, value(X), value(V)); .print(one(V));\n"
          "  .send(bob, askAll, value(Y), L); .print(all(L)); .stopMAS.\n");
  b.agent("bob", "value(42).\nvalue(43).\n");
  run_hosts({&a, &b});
  EXPECT_EQ(a.status, 0);
  EXPECT_TRUE(a.printed("[alice] one(42)")) << a.dump();
  EXPECT_TRUE(a.printed("[alice] all([value(42)[source(bob)],value(43)[source(bob)]])"))
      << a.dump();
}

TEST(RemoteAgents, TellHowAndUntellCrossHosts) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent(
      "alice",
      "!go.\n+!go <- .send(bob, tell, mark); .send(bob, untell, mark);\n"
      "  .send(bob, tellHow, \"+!greet[source(S)] <- .print(greeted); .send(S, tell, done).\");\n"
      "  .send(bob, achieve, greet).\n+done <- .stopMAS.\n");
  b.agent("bob", "+mark <- .print(marked).\n-mark <- .print(unmarked).\n");
  run_hosts({&a, &b});
  EXPECT_EQ(a.status, 0) << a.dump() << b.dump();
  EXPECT_EQ(b.output(),
            (std::vector<std::string>{"[bob] marked", "[bob] unmarked", "[bob] greeted"}))
      << b.dump();
}

TEST(RemoteAgents, AllNamesAndBroadcastReachEveryHost) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport()), c("c", bus.transport());
  a.agent("alice",
          "!go.\n+!go <- .all_names(L); .sort(L, S); .print(S); .broadcast(tell, ping).\n"
          "+pong[source(S)] : .count(pong[source(_)], 2) <- .stopMAS.\n");
  b.agent("bob", "+ping[source(S)] <- .print(ping); .send(S, tell, pong).\n");
  c.agent("carol", "+ping[source(S)] <- .print(ping); .send(S, tell, pong).\n");
  run_hosts({&a, &b, &c});
  EXPECT_EQ(a.status, 0) << a.dump();
  EXPECT_EQ(c.status, 0) << c.dump();
  EXPECT_TRUE(a.printed("[alice] [alice,bob,carol]")) << a.dump();
  EXPECT_TRUE(b.printed("[bob] ping")) << b.dump();
  EXPECT_TRUE(c.printed("[carol] ping")) << c.dump();
}

TEST(RemoteAgents, KillAgentOnAnotherHostMakesItGoneEverywhere) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent("alice",
          "!go.\n+!go <- .kill_agent(bob); .all_names(L); .sort(L, S); .print(S);\n"
          "  .send(bob, tell, x).\n-!go[error(E)] <- .print(failed(E)); .wait(100); .send(carol, "
          "achieve, names).\n"
          "+names(L) <- .print(carol_sees(L)); .stopMAS.\n");
  b.agent("bob", "");
  b.agent(
      "carol",
      "+!names[source(S)] <- .all_names(L); .sort(L, Sorted); .send(S, tell, names(Sorted)).\n");
  run_hosts({&a, &b});
  EXPECT_EQ(a.status, 0) << a.dump();
  EXPECT_TRUE(a.printed("[alice] [alice,carol]")) << a.dump();
  const auto out = a.output();
  EXPECT_TRUE(std::any_of(out.begin(), out.end(), [](const std::string& l) {
    return l.find("[alice] failed(") == 0;
  })) << a.dump();
  EXPECT_TRUE(a.printed("[alice] carol_sees([alice,carol])")) << a.dump();
}

TEST(RemoteAgents, CreateAgentAtAnotherHostStartsItThere) {
  LocalBus bus;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("teamd-transport-create-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "dave.asl")
      << "!hello.\n+!hello <- .print(dave_started); .send(alice, tell, up).\n";
  Host a("a", bus.transport()), b("b", bus.transport());
  b.options.library_paths = {dir.string()};
  a.agent("alice", "!go.\n+!go <- teamd.create_agent_at(b, dave, \"" + (dir / "dave.asl").string() +
                       "\").\n+up[source(S)] <- .print(up(S)); .stopMAS.\n");
  b.agent("bob", "");
  run_hosts({&a, &b});
  std::filesystem::remove_all(dir);
  EXPECT_EQ(a.status, 0) << a.dump() << b.dump();
  EXPECT_TRUE(b.printed("[dave] dave_started")) << b.dump();
  EXPECT_TRUE(a.printed("[alice] up(dave)")) << a.dump();
}

TEST(RemoteAgents, MessagesBetweenTwoAgentsKeepTheirOrder) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent("alice", "!go.\n+!go <- for (.range(I, 1, 300)) { .send(bob, tell, n(I)) }.\n");
  b.agent(
      "bob",
      "last(0).\n+n(I)[source(alice)] : last(J) & I == J + 1 <- -+last(I); -n(I)[source(alice)];\n"
      "  if (I == 300) { .print(in_order); .stopMAS }.\n+n(I) <- .print(out_of_order(I)); "
      ".stopMAS(0, 1).\n");
  run_hosts({&a, &b});
  EXPECT_EQ(b.status, 0) << b.dump();
  EXPECT_TRUE(b.printed("[bob] in_order")) << b.dump();
}

TEST(RemoteAgents, AHostCutOffMakesItsAgentsLostMembersForTheOthers) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent("alice", "");
  b.agent(
      "bob",
      "!go.\n+!go <- .send(alice, tell, hi).\n"
      "+member_lost(A)[source(percept)] <- .print(lost(A)); !again.\n"
      "+!again <- .send(alice, tell, again).\n-!again <- .print(cannot_send); .stopMAS(0, 5).\n");
  std::vector<std::string> names{"a", "b"};
  a.start();
  b.start();
  a.run_after(names);
  b.run_after(names);
  for (int i = 0; i < 200 && !a.runtime->find_agent("alice"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  bus.cut("a");
  b.join();
  a.runtime->stop(0);
  a.join();
  EXPECT_EQ(b.status, 5) << b.dump();
  EXPECT_TRUE(b.printed("[bob] lost(alice)")) << b.dump();
  EXPECT_TRUE(b.printed("[bob] cannot_send")) << b.dump();
}

// The directory facilitator across hosts: a provider registered on b is found from a; b
// cut off, its registrations go with it.
TEST(RemoteAgents, TheDirectoryIsSharedAndAHostGoneTakesItsProvidersWithIt) {
  LocalBus bus;
  Host a("a", bus.transport()), b("b", bus.transport());
  a.agent("alice",
          "!go.\n+!go <- .wait({+up}); .df_search(\"shop\", L1); .print(first(L1)); "
          ".wait({+member_lost(bob)}); .df_search(\"shop\", L2); .print(then(L2)); .stopMAS.\n");
  b.agent("bob", "!r.\n+!r <- .df_register(\"shop\"); .wait(100); .send(alice, tell, up).\n");
  std::vector<std::string> names{"a", "b"};
  a.start();
  b.start();
  a.run_after(names);
  b.run_after(names);
  for (int i = 0; i < 300 && !a.printed("[alice] first([bob])"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  bus.cut("b");
  a.join();
  b.runtime->stop(0);
  b.join();
  EXPECT_TRUE(a.printed("[alice] first([bob])")) << a.dump();
  EXPECT_TRUE(a.printed("[alice] then([])")) << a.dump();
}

}  // namespace
}  // namespace teamd::transport_testing
