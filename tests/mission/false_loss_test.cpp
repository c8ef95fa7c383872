// Issue 14: false robot losses under load. A member's robot link that drops, comes back and
// drops again while its agent is busy reaches the agent as one delivery (down, up, down):
// the teamwork library's grace check, a `.wait(body_up(_), Grace)` then a look at the
// beliefs, saw no body_up and a body still down when the first outage's grace ended, and
// declared the member lost although neither outage lasted the grace (the 30-minute harsh
// soak at load 18-24: 3 missions in 138 ended MISSION IMPOSSIBLE so). The bridge now stamps
// body_down with the mission time the link went down (since(Ms)), and the library counts the
// member lost only if that same outage is still on at the end and began the grace before.
//
// The real teamd binary on one worker thread, speed 1, two scripted robots on raw sockets:
// Flapper drops at t0, is back at t0 + 2.2 s for 150 ms, then back for good at t0 + 4.7 s
// (outages of 2.2 s and 2.35 s, grace 3.5 s); its agent is busy in one 3-second step from
// t0 + 0.1 s (so it perceives the second connection and drop together). Goner drops at about
// the same time and never comes back: its agent must still be declared lost (a true loss).
// A third agent keeps the worker busy (so the busy step runs on the worker, as a starved
// agent's would, and not on the io thread, which lends itself to an idle runtime's turns).
#include <fstream>

#include "mission_run.h"
#include "raw_robots.h"

namespace teamd::mission_testing {
namespace {

// The member's program: link_grace(3500), the library, and a LOST line where the library
// would leave the team (no team here: the first plan for +!tw_link_lost is this one).
std::string member_program(bool busy) {
  std::string text =
      "link_grace(3500).\n"
      "+!tw_link_lost(Why) <- .print(\"LOST \", Why).\n"
      "{ include(\"teamwork.asl\") }\n"
      "!finish.\n"
      "+!finish <- .wait(11000); .print(\"done\"); .stopMAS.\n";
  if (busy) {
    // One step that takes 3 s of real time: the worker thread runs nothing else meanwhile.
    // A fast engine gets through the default 50,000,000 resolution steps in less than that
    // (then the budget, not the clock, ends the spin): the agent's own budget is raised.
    text +=
        "spin_until(U) :- .range(_, 1, 1000000000) & .nano_time(T) & T >= U.\n"
        "+nxt_disconnected(_, _) : not busy_once <-\n"
        "    +busy_once; .wait(100);\n"
        "    .nano_time(N0); .print(\"busy\");\n"
        "    ?spin_until(N0 + 3000000000);\n"
        "    .print(\"not busy\").\n";
  }
  return text;
}

TEST(FalseLoss, ALinkBackAndDownAgainWhileItsAgentIsBusyIsNoLoss) {
  TempDir dir("false-loss");
  // Visit 1: HELLO, hang up 1.5 s later (t0). Visit 2: HELLO at t0 + 2.2 s, hang up at
  // t0 + 2.35 s. Visit 3: HELLO at t0 + 4.7 s, stays. Before the fix the first grace ended
  // (t0 + 3.5 s) with the second outage believed and no body_up seen: LOST.
  ScriptedRobot flapper("Flapper", {{0, 1500}, {2200, 2350}, {4700, -1}});
  ScriptedRobot goner("Goner", {{0, 1500}});
  ASSERT_FALSE(flapper.url().empty());
  ASSERT_FALSE(goner.url().empty());
  std::ofstream(dir.file("flappy.asl")) << member_program(true);
  std::ofstream(dir.file("goner.asl")) << member_program(false);
  std::ofstream(dir.file("ticker.asl")) << "!tick.\n+!tick <- !tick.\n";
  const std::string project = dir.file("flap.mas2j");
  std::ofstream(project) << "MAS flap {\n    agents:\n"
                         << "        flappy flappy.asl [max_query_steps=1000000000, nxt=\""
                         << flapper.url() << "\", nxt_name=\"Flapper\", nxt_role=\"doctor\"];\n"
                         << "        goner goner.asl [nxt=\"" << goner.url()
                         << "\", nxt_name=\"Goner\", nxt_role=\"doctor\"];\n"
                         << "        ticker ticker.asl;\n}\n";
  ChildProcess teamd(
      {teamd_binary(), "--threads", "1", "--speed", "1", "--max-time", "40", project});
  Mission m = finish(teamd, 45000);
  const std::string context = m.out + m.err;
  EXPECT_EQ(m.status, 0) << context;
  ASSERT_TRUE(m.has("[flappy] busy")) << context;
  ASSERT_TRUE(m.has("[flappy] not busy")) << context;
  EXPECT_EQ(flapper.visits_played(), 3) << context;
  EXPECT_FALSE(m.has("[flappy] LOST")) << context;
  // A robot gone for good is still lost (after the grace, not before).
  EXPECT_TRUE(m.has("[goner] LOST the robot closed the connection")) << context;
}

}  // namespace
}  // namespace teamd::mission_testing
