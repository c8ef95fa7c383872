// A host cut off long enough for the others to count it lost, and back: the team was
// repaired without its agents, so they must leave it (member_lost(Me) at each of them, the
// teamwork library's loss percept) and what they do meanwhile must not count. The simulated
// rescue of tests/teamwork (no robots) over three in-process hosts joined by a LocalBus.
#include <teamd/transport.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "host_fixture.h"

namespace teamd::transport_testing {
namespace {

bool wait_printed(Host& h, const std::string& text, int ms) {
  for (int i = 0; i < ms / 20; ++i) {
    for (const std::string& l : h.output())
      if (l.find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int count_printed(Host& h, const std::string& text) {
  auto out = h.output();
  return static_cast<int>(std::count_if(out.begin(), out.end(), [&](const std::string& l) {
    return l.find(text) != std::string::npos;
  }));
}

// The doctors of tests/teamwork/projects/rescue, slow on injured(1): the one attending it
// is cut off meanwhile.
const char* kDoctor =
    "{ include(\"teamwork.asl\") }\n{ include(\"plan_p.asl\") }\navailable_requirements([r2]).\n"
    "+!perform(rescue, a2, injured(1), attended(Me)) <- .my_name(Me);\n"
    "    .print(\"attending injured(1)\"); .wait(3000); .print(\"attended injured(1)\").\n"
    "+!perform(rescue, a2, I, attended(Me)) <- .my_name(Me); .wait(100); .print(\"attended \", "
    "I).\n";

TEST(LostHost, ItsAgentsLeaveTheTeamThatWasRepairedWithoutThemAndNothingCountsTwice) {
  LocalBus bus;
  Host a("a", bus.transport(), 40), b("b", bus.transport(), 40), c("c", bus.transport(), 40);
  for (Host* h : {&a, &b, &c})
    h->options.library_paths = {std::string(TEAMD_SOURCE_DIR) + "/teamwork",
                                std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/projects/rescue"};
  a.agent("rescuer", "{ include(\"rescuer_all.asl\") }\n");  // both doctors in the team
  b.agent("doctor1", kDoctor);
  c.agent("doctor2", kDoctor);
  std::vector<std::string> names{"a", "b", "c"};
  for (Host* h : {&a, &b, &c}) h->start();
  for (Host* h : {&a, &b, &c}) h->run_after(names);
  Host* first = nullptr;
  for (int i = 0; i < 1000 && !first; ++i) {
    if (count_printed(b, "[doctor1] attending injured(1)")) first = &b;
    if (count_printed(c, "[doctor2] attending injured(1)")) first = &c;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_NE(first, nullptr) << a.dump() << b.dump() << c.dump();
  const std::string gone = first == &b ? "doctor1" : "doctor2";
  bus.cut(first->name);  // the others count it lost: the team repairs without it
  EXPECT_TRUE(wait_printed(a, "member " + gone + " lost (lost)", 5000)) << a.dump();
  bus.rejoin(first->name);  // back, before its patient is done
  EXPECT_TRUE(
      wait_printed(*first, "[" + gone + "] teamwork: counted lost by the team for rescue", 5000))
      << first->dump();
  for (Host* h : {&a, &b, &c}) h->join();
  EXPECT_EQ(a.status, 0) << a.dump();
  // injured(1) attended once, by the other doctor: the lost one's work does not count.
  const std::string other = gone == "doctor1" ? "doctor2" : "doctor1";
  std::string done;
  for (const std::string& l : a.output())
    if (l.rfind("[rescuer] mission accomplished: ", 0) == 0) done = l;
  ASSERT_FALSE(done.empty()) << a.dump() << b.dump() << c.dump();
  std::size_t times = 0;
  for (auto at = done.find("injured(1)-"); at != std::string::npos;
       at = done.find("injured(1)-", at + 1))
    ++times;
  EXPECT_EQ(times, 1u) << done;
  EXPECT_NE(done.find("injured(1)-" + other), std::string::npos) << done;
  EXPECT_EQ(count_printed(*first, "attended injured(1)"), 0) << first->dump();
}

// The initiator's host cut off and back: its members counted it lost (initiator_lost) and
// ended the task; told so, it ends the task as impossible too (lost(rescuer)).
TEST(LostHost, AnInitiatorCountedLostEndsItsTaskAsImpossible) {
  LocalBus bus;
  Host a("a", bus.transport(), 40), b("b", bus.transport(), 40), c("c", bus.transport(), 40);
  for (Host* h : {&a, &b, &c})
    h->options.library_paths = {std::string(TEAMD_SOURCE_DIR) + "/teamwork",
                                std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/projects/rescue"};
  a.agent("rescuer", "{ include(\"rescuer_all.asl\") }\n");
  b.agent("doctor1", kDoctor);
  c.agent("doctor2", kDoctor);
  std::vector<std::string> names{"a", "b", "c"};
  for (Host* h : {&a, &b, &c}) h->start();
  for (Host* h : {&a, &b, &c}) h->run_after(names);
  ASSERT_TRUE(wait_printed(a, "[rescuer] found injured(1)", 10000)) << a.dump();
  bool attending = false;  // either doctor, on its 3 s of care
  for (int i = 0; i < 500 && !attending; ++i) {
    attending = count_printed(b, "attending injured(1)") + count_printed(c, "attending injured(1)");
    if (!attending) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(attending) << b.dump() << c.dump();
  bus.cut("a");
  EXPECT_TRUE(wait_printed(b, "[doctor1] teamwork: initiator rescuer of rescue lost", 5000))
      << b.dump();
  bus.rejoin("a");
  a.join();
  EXPECT_EQ(a.status, 3) << a.dump();
  EXPECT_TRUE(wait_printed(a, "[rescuer] mission impossible: lost(rescuer)", 100)) << a.dump();
  b.runtime->stop(0);
  c.runtime->stop(0);
  b.join();
  c.join();
}

}  // namespace
}  // namespace teamd::transport_testing
