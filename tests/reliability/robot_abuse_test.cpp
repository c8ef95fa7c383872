// Issue 14, defect 2: robots that try to exhaust teamd's memory, with the real teamd binary
// over loopback TCP. A robot that floods PINGs and never reads the PONGs: the link's write
// queue is bounded (max_queued_write_bytes), teamd names the robot and resets the link, its
// memory stays small. A robot that floods FOUND reports with new keys: at most nxt_max_found
// distinct keys become percepts, with one warning naming the robot.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "measures.h"
#include "process_fixture.h"
#include "sanitizer_pace.h"
#include "wire/message_codec.h"

namespace teamd::reliability {
namespace {

// A teamd-profile robot on 127.0.0.1: accepts connections one after another, says HELLO,
// then writes what `next(i)` returns (one PACKET per message) as fast as the socket takes it;
// reads what the PC sends only when `reads`.
class AbusiveRobot {
 public:
  AbusiveRobot(bool reads, std::function<std::string(long)> next)
      : reads_(reads), next_(std::move(next)) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    const int small = 4096;  // inherited by accepted sockets: the robot takes little
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 4) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      return;
    url_ = "tcp://127.0.0.1:" + std::to_string(ntohs(a.sin_port));
    thread_ = std::thread([this] { serve(); });
  }
  ~AbusiveRobot() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    ::close(fd_);
  }
  const std::string& url() const { return url_; }
  long connections() const { return connections_.load(); }
  long sent() const { return sent_.load(); }

 private:
  void serve() {
    while (!quit_) {
      pollfd l{fd_, POLLIN, 0};
      if (::poll(&l, 1, 50) <= 0) continue;
      const int link = ::accept(fd_, nullptr, nullptr);
      if (link < 0) continue;
      ++connections_;
      talk(link);
      ::close(link);
    }
  }
  void talk(int link) {
    std::vector<std::uint8_t> out;
    nxt::encode_message("HELLO Abuser doctor 1 7", nxt::robot_max_payload, out);
    std::size_t written = 0;
    while (!quit_) {
      if (written == out.size()) {
        out.clear();
        written = 0;
        for (int i = 0; i < 100; ++i)
          nxt::encode_message(next_(sent_++), nxt::robot_max_payload, out);
      }
      pollfd p{link, static_cast<short>(POLLOUT | (reads_ ? POLLIN : 0)), 0};
      if (::poll(&p, 1, 100) < 0) return;
      if (p.revents & POLLIN) {
        std::uint8_t buf[4096];
        if (::read(link, buf, sizeof buf) <= 0) return;
      } else if (p.revents & POLLOUT) {
        const ssize_t n = ::send(link, out.data() + written, out.size() - written, MSG_NOSIGNAL);
        if (n <= 0) return;
        written += static_cast<std::size_t>(n);
      } else if (p.revents & (POLLERR | POLLHUP)) {
        return;
      }
    }
  }

  bool reads_;
  std::function<std::string(long)> next_;
  int fd_ = -1;
  std::string url_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::atomic<long> connections_{0}, sent_{0};
};

TEST(RobotAbuse, a_robot_flooding_pings_and_never_reading_cannot_grow_the_write_queue) {
  AbusiveRobot robot(false, [](long i) { return "PING " + std::to_string(i % 1000000); });
  ASSERT_FALSE(robot.url().empty());
  MissionDir dir;
  dir.write("abused.asl", "+nxt_connected(R) <- .print(\"connected \", R).\n");
  // Under ASan teamd answers the flood more slowly: in 8 s its PONGs (about 2 MB) could all fit
  // in the sockets' kernel buffers and the queue never filled (CI, 194,400 PINGs). The flood
  // lasts as much longer as the build is slower.
  const int flood_ms = static_cast<int>(8000 * std::min(2.0, teamd::testing::sanitizer_slowdown));
  dir.write("timer.asl",
            "!go.\n+!go <- .wait(" + std::to_string(flood_ms) + "); .print(\"done\"); .stopMAS.\n");
  const std::string mas2j = dir.write("abuse.mas2j",
                                      "MAS abuse {\n  agents:\n"
                                      "    abused abused.asl [nxt=\"" +
                                          robot.url() +
                                          "\", nxt_name=\"Abuser\", nxt_role=\"doctor\"];\n"
                                          "    timer timer.asl;\n}\n");
  ChildProcess teamd(teamd_args({mas2j, "--threads", "2", "--max-time", "40"}));
  long peak_kib = 0;
  std::optional<int> status;
  while (!(status = teamd.wait_exit(100))) peak_kib = std::max(peak_kib, resident_kib(teamd.pid()));
  wait_for_end_of_output(teamd);
  EXPECT_EQ(*status, 0) << describe(teamd);
#if defined(TEAMD_UNDER_TSAN)
  // Under TSan on a loaded machine teamd drains too slowly for the queue to fill before the
  // heartbeat gives the link up (seen: "nothing from the robot for 4489 ms", 195,200 PINGs);
  // either way the link ends and the queue stays bounded.
  const bool ended = teamd.err().find("write queue full") != std::string::npos ||
                     teamd.err().find("nxt Abuser: link lost") != std::string::npos;
  EXPECT_TRUE(ended) << describe(teamd);
#else
  EXPECT_NE(teamd.err().find("robot Abuser (" + robot.url() + "): write queue full"),
            std::string::npos)
      << describe(teamd);
#endif
  EXPECT_GT(robot.sent(), 100000) << describe(teamd);
#if !defined(TEAMD_UNDER_ASAN) && !defined(TEAMD_UNDER_TSAN)
  // The bound holds for the plain build. Under a sanitizer the resident size says nothing of
  // the queue: ASan keeps up to 256 MiB of freed memory in quarantine (204 MiB seen in CI),
  // TSan's shadow multiplies everything.
  EXPECT_LT(peak_kib, 64 * 1024) << "teamd's memory grew to " << peak_kib << " KiB";
#endif
  std::printf("ping flood: %ld PINGs, %ld connections, teamd peak RSS %ld KiB\n", robot.sent(),
              robot.connections(), peak_kib);
}

TEST(RobotAbuse, a_robot_flooding_found_reports_makes_at_most_nxt_max_found_percepts) {
  AbusiveRobot robot(
      true, [](long i) { return "FOUND " + std::to_string(i % 999999 + 1) + " 10 20 Red"; });
  ASSERT_FALSE(robot.url().empty());
  MissionDir dir;
  dir.write(
      "abused.asl",
      "!count.\n"
      "+!count <- .wait(4000); .count(found(_, _, _, _), N); .print(\"found \", N); .stopMAS.\n");
  const std::string mas2j = dir.write("abuse.mas2j",
                                      "MAS abuse {\n  agents:\n"
                                      "    abused abused.asl [nxt=\"" +
                                          robot.url() +
                                          "\", nxt_name=\"Abuser\", nxt_role=\"rescuer\", "
                                          "nxt_max_found=50];\n}\n");
  ChildProcess teamd(teamd_args({mas2j, "--threads", "2", "--max-time", "40"}));
  const auto status = teamd.wait_exit(40000);
  wait_for_end_of_output(teamd);
  ASSERT_TRUE(status) << describe(teamd);
  EXPECT_EQ(*status, 0) << describe(teamd);
  EXPECT_TRUE(teamd.out().find("[abused] found 50\n") != std::string::npos) << describe(teamd);
  EXPECT_NE(teamd.err().find(
                "teamd: agent abused: robot Abuser reported more than 50 distinct FOUND keys "
                "(nxt_max_found); new keys are ignored from now on"),
            std::string::npos)
      << describe(teamd);
  EXPECT_GT(robot.sent(), 1000) << describe(teamd);
}

}  // namespace
}  // namespace teamd::reliability
