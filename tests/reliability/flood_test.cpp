// A robot that floods its link cannot starve the other agents: the real teamd binary with one
// agent bound over loopback TCP to a robot that sends POSE reports as fast as the socket
// takes them, while two other agents play a thousand rounds of ping-pong and then stop the
// MAS. The rounds finish (status 0, not --max-time's 124), the flooded agent still sees its
// robot, teamd's memory stays bounded, and the link is closed politely at the end.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>
#include <thread>

#include "measures.h"
#include "process_fixture.h"
#include "wire/message_codec.h"

namespace teamd::reliability {
namespace {

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// A teamd-profile robot on 127.0.0.1 that says HELLO and then writes POSE messages (one
// PACKET each, as a LeJOS flush sends them) for as long as the PC keeps the link open.
class FloodingRobot {
 public:
  FloodingRobot() : listener_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(listener_.get(), reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listener_.get(), 1) != 0 ||
        ::getsockname(listener_.get(), reinterpret_cast<sockaddr*>(&a), &len) != 0)
      return;
    url_ = "tcp://127.0.0.1:" + std::to_string(ntohs(a.sin_port));
    thread_ = std::thread([this] { serve(); });
  }
  ~FloodingRobot() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
  }
  const std::string& url() const { return url_; }
  long messages_sent() const { return sent_.load(); }
  bool saw_polite_close() const { return polite_close_.load(); }
  bool connected() const { return connected_.load(); }

 private:
  void serve() {
    pollfd l{listener_.get(), POLLIN, 0};
    while (!quit_ && ::poll(&l, 1, 50) == 0) {
    }
    if (quit_) return;
    Fd link(::accept(listener_.get(), nullptr, nullptr));
    if (link.get() < 0) return;
    connected_ = true;
    std::vector<std::uint8_t> out;
    nxt::encode_message("HELLO Flooder doctor 1 7", nxt::robot_max_payload, out);
    // A batch of 200 POSE messages with changing values, written again and again.
    std::vector<std::uint8_t> batch;
    for (int i = 0; i < 200; ++i)
      nxt::encode_message("POSE " + std::to_string(i) + " " + std::to_string(200 - i) + " 90",
                          nxt::robot_max_payload, batch);
    nxt::MessageDecoder from_pc;
    std::size_t written = 0;
    while (!quit_) {
      if (written == out.size()) {
        out = batch;
        written = 0;
        sent_ += 200;
      }
      pollfd p{link.get(), POLLIN | POLLOUT, 0};
      if (::poll(&p, 1, 100) < 0) break;
      if (p.revents & POLLIN) {
        std::uint8_t buf[4096];
        const ssize_t n = ::read(link.get(), buf, sizeof buf);
        if (n <= 0) break;
        std::vector<std::string> ignored;
        (void)from_pc.feed({buf, static_cast<std::size_t>(n)}, ignored);
        if (from_pc.end_of_stream()) {
          polite_close_ = true;
          break;
        }
      } else if (p.revents & POLLOUT) {
        const ssize_t n =
            ::send(link.get(), out.data() + written, out.size() - written, MSG_NOSIGNAL);
        if (n <= 0) break;
        written += static_cast<std::size_t>(n);
      } else if (p.revents & (POLLERR | POLLHUP)) {
        break;
      }
    }
  }

  Fd listener_;
  std::string url_;
  std::thread thread_;
  std::atomic<bool> quit_{false}, connected_{false}, polite_close_{false};
  std::atomic<long> sent_{0};
};

TEST(Flood, a_robot_flooding_its_link_does_not_starve_the_other_agents) {
  FloodingRobot robot;
  ASSERT_FALSE(robot.url().empty());
  MissionDir dir;
  // The rounds start once the flooded agent has taken its first pose, so the flood is under
  // way and being read (a MAS that never delivers a pose never ends: --max-time fails it).
  // It takes the latest pose each cycle (the outbox keeps only the newest), a few per
  // thousand rounds: the rounds are fast.
  dir.write("flooded.asl",
            "+nxt_connected(R) <- .print(\"connected \", R).\n"
            "seen(0).\n"
            "+pose(_, _, _) : seen(0) <- -+seen(1); .send(ping, achieve, round(1)).\n"
            "+pose(_, _, _) : seen(N) <- -+seen(N + 1).\n");
  dir.write("ping.asl",
            "+!round(N) : N > 1000 <- .send(flooded, askOne, seen(S), seen(S));\n"
            "    .print(\"rounds done; the flooded agent took \", S, \" poses\"); .stopMAS.\n"
            "+!round(N) <- .send(pong, achieve, ping(N)).\n");
  dir.write("pong.asl", "+!ping(N)[source(S)] <- .send(S, achieve, round(N + 1)).\n");
  const std::string mas2j = dir.write("flood.mas2j",
                                      "MAS flood {\n  agents:\n"
                                      "    flooded flooded.asl [nxt=\"" +
                                          robot.url() +
                                          "\", nxt_name=\"Flooder\", nxt_role=\"doctor\"];\n"
                                          "    ping ping.asl;\n    pong pong.asl;\n}\n");
  ChildProcess teamd(teamd_args({mas2j, "--threads", "2", "--max-time", "60"}));
  ASSERT_TRUE(teamd.wait_for("[flooded] connected Flooder", 20000)) << describe(teamd);
  long peak_kib = 0;
  std::optional<int> status;
  while (!(status = teamd.wait_exit(100))) peak_kib = std::max(peak_kib, resident_kib(teamd.pid()));
  wait_for_end_of_output(teamd);
  EXPECT_EQ(*status, 0) << "the ping-pong did not finish under the flood\n" << describe(teamd);
  // The flooded agent was not starved either: it took poses and answered the ask.
  const auto took = teamd.line_after("[ping] rounds done; the flooded agent took ", 1000);
  ASSERT_TRUE(took) << describe(teamd);
  EXPECT_GT(std::stol(*took), 0) << describe(teamd);
  // The flood was real and lasted until the end: teamd kept reading (the socket takes
  // only what teamd reads) and closed the link the LeJOS way when the MAS stopped.
  EXPECT_GT(robot.messages_sent(), 20000) << describe(teamd);
  EXPECT_TRUE(robot.saw_polite_close()) << describe(teamd);
  EXPECT_LT(peak_kib, 512 * 1024) << "teamd's memory grew to " << peak_kib
                                  << " KiB under the flood";
  std::printf("flood: %ld POSE messages sent, %s taken by the agent, teamd peak RSS %ld KiB\n",
              robot.messages_sent(), took->c_str(), peak_kib);
}

}  // namespace
}  // namespace teamd::reliability
