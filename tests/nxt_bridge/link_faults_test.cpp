// Issue 14, defects 2 and 4, at the link level. A fault-injecting link destroyed while its
// delay timer's handler is already queued (the fake NXT dropping a link under delay_ms):
// the handler touched the destroyed wrapper (double free, std::bad_function_call in
// fake-nxt); now the delayed write completes once, with `closed`. A socket link whose peer
// reads nothing keeps at most max_queued_write_bytes queued and then fails the write with
// write_backlog, naming the robot.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <chrono>
#include <thread>

#include "link/faulty_link.h"
#include "link/link_factory.h"
#include "link/memory_link.h"

namespace teamd::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(LinkFaults, a_faulty_link_destroyed_with_its_delay_handler_queued_completes_the_write_once) {
  boost::asio::io_context io;
  Clock clock(1);
  auto links = make_memory_pair(io.get_executor(), io.get_executor(), clock);
  LinkFaults faults;
  faults.delay_ms = 1;
  auto faulty = make_faulty_link(std::move(links.first), faults, io.get_executor(), clock);
  int calls = 0;
  std::optional<Status> result;
  faulty->async_write(Bytes{1, 2, 3}, [&](Status st) {
    ++calls;
    result = st;
  });
  // The link goes in a handler queued before the reactor sees the timer expire: the timer's
  // handler is then queued too, and runs after the link is gone.
  boost::asio::post(io, [&] { faulty.reset(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (int i = 0; i < 20 && io.poll() > 0;) ++i;
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(result);
  EXPECT_FALSE(*result);
  if (!*result) {
    EXPECT_EQ(result->error().kind, ErrorKind::closed);
  }
}

TEST(LinkFaults, a_peer_that_reads_nothing_cannot_grow_the_write_queue) {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  const int small = 4096;
  ::setsockopt(listener, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(listener, 1), 0);
  ASSERT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&a), &len), 0);
  const std::string url = "tcp://127.0.0.1:" + std::to_string(ntohs(a.sin_port));

  boost::asio::io_context io;
  Clock clock(1);
  auto link = make_link(io.get_executor(), clock, url, "Sloth");
  ASSERT_TRUE(link);
  std::optional<Status> connected;
  (*link)->async_connect(2000, [&](Status st) { connected = st; });
  while (!connected) io.run_one();
  ASSERT_TRUE(*connected) << connected->error().describe();
  const int peer = ::accept(listener, nullptr, nullptr);  // and never reads
  ASSERT_GE(peer, 0);

  std::size_t ok = 0, failed = 0;
  std::optional<Error> first_failure;
  const std::size_t writes = 40000;  // 40 MB of 1 KB writes: far more than any socket buffer
  for (std::size_t i = 0; i < writes; ++i) {
    (*link)->async_write(Bytes(1024, 0x41), [&](Status st) {
      if (st) {
        ++ok;
      } else {
        ++failed;
        if (!first_failure) first_failure = st.error();
      }
    });
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (failed == 0 && std::chrono::steady_clock::now() < end)
    io.run_for(std::chrono::milliseconds(10));
  io.run_for(std::chrono::milliseconds(200));  // what the kernel still takes
  EXPECT_GT(failed, 0u) << ok << " writes went out, none was refused";
  ASSERT_TRUE(first_failure);
  EXPECT_EQ(first_failure->kind, ErrorKind::write_backlog);
  EXPECT_NE(first_failure->message.find("robot Sloth (" + url + "): write queue full: "),
            std::string::npos)
      << first_failure->message;
  // What was queued is bounded by the limit (plus what the kernel buffers took).
  EXPECT_LT(ok * 1024, max_queued_write_bytes + (std::size_t{16} << 20));
  (*link)->abort();
  ::close(peer);
  ::close(listener);
}

}  // namespace
}  // namespace teamd::nxt
