// Robot links: URLs, TCP over loopback, in-process pipes, the polite close, and bt:// on a
// machine without Bluetooth.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <optional>

#include "link/faulty_link.h"
#include "link/link_address.h"
#include "link/link_factory.h"
#include "link/memory_link.h"

namespace teamd::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(LinkAddress, ParsesTheThreeSchemes) {
  auto bt = parse_link_address("bt://00:16:53:12:AD:91");
  ASSERT_TRUE(bt);
  EXPECT_EQ(bt->scheme, LinkAddress::Scheme::bt);
  EXPECT_EQ(bt->channel, 1);
  EXPECT_EQ(bt->bt[5], 0x91);
  EXPECT_EQ(bt->url(), "bt://00:16:53:12:AD:91/1");
  auto bt3 = parse_link_address("bt://00:16:53:0f:95:41/3");
  ASSERT_TRUE(bt3);
  EXPECT_EQ(bt3->channel, 3);
  auto tcp = parse_link_address("tcp://127.0.0.1:5555");
  ASSERT_TRUE(tcp);
  EXPECT_EQ(tcp->host, "127.0.0.1");
  EXPECT_EQ(tcp->port, 5555);
  EXPECT_TRUE(parse_link_address("mem://rescuer"));
  for (auto bad : {"bt://00:16:53:12:AD", "bt://00:16:53:12:AD:91/0", "bt://00-16-53-12-AD-91",
                   "tcp://host", "tcp://:1", "tcp://h:99999", "usb://x", "mem://"}) {
    auto r = parse_link_address(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::bad_address);
  }
}

// Runs `io` until `done` or a real-time limit.
template <class Pred>
void run_until(boost::asio::io_context& io, Pred done, int limit_ms = 5000) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(limit_ms);
  while (!done() && std::chrono::steady_clock::now() < end) {
    io.run_for(std::chrono::milliseconds(5));
    if (io.stopped()) io.restart();
  }
}

void exchange_over(boost::asio::io_context& io, const Clock& clock, const std::string& url,
                   LinkListener& listener) {
  std::unique_ptr<RobotLink> server;
  listener.async_accept([&](Result<std::unique_ptr<RobotLink>> r) {
    ASSERT_TRUE(r) << r.error().describe();
    server = std::move(*r);
  });
  auto client = make_link(io.get_executor(), clock, url, "Tester");
  ASSERT_TRUE(client);
  std::optional<Status> connected;
  (*client)->async_connect(2000, [&](Status st) { connected = st; });
  run_until(io, [&] { return connected && server; });
  ASSERT_TRUE(connected && *connected) << (connected ? connected->error().describe() : "timeout");
  ASSERT_TRUE(server);
  Bytes got, buffer(64);
  std::function<void()> read_more = [&] {
    server->async_read_some(buffer, [&](Result<std::size_t> r) {
      if (!r) {
        got.push_back(0xEE);  // marks the end
        return;
      }
      got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(*r));
      read_more();
    });
  };
  read_more();
  (*client)->async_write(Bytes{0x04, 0x00, 0x00, 0x02, 0x61, 0x31},
                         [](Status st) { ASSERT_TRUE(st); });
  bool closed = false;
  (*client)->async_close(10, [&] { closed = true; });
  run_until(io, [&] { return closed && !got.empty() && got.back() == 0xEE; });
  EXPECT_TRUE(closed);
  // The polite close: the data, then 00 00, then end of stream.
  EXPECT_EQ(got, (Bytes{0x04, 0x00, 0x00, 0x02, 0x61, 0x31, 0x00, 0x00, 0xEE}));
}

TEST(Link, TcpOverLoopbackCarriesBytesAndClosesPolitely) {
  boost::asio::io_context io;
  Clock clock;
  auto listener = make_listener(io.get_executor(), clock, "tcp://127.0.0.1:0");
  ASSERT_TRUE(listener) << listener.error().describe();
  const std::string url = (*listener)->url();
  EXPECT_NE(url, "tcp://127.0.0.1:0");
  exchange_over(io, clock, url, **listener);
}

TEST(Link, InProcessLinksBehaveLikeTcp) {
  boost::asio::io_context io;
  Clock clock;
  auto listener = make_listener(io.get_executor(), clock, "mem://link-test");
  ASSERT_TRUE(listener);
  EXPECT_FALSE(make_listener(io.get_executor(), clock, "mem://link-test")) << "name taken";
  exchange_over(io, clock, "mem://link-test", **listener);
}

TEST(Link, ConnectingToNobodyIsRefusedWithTheRobotsName) {
  boost::asio::io_context io;
  Clock clock;
  for (std::string url : {"mem://nobody-here", "tcp://127.0.0.1:1"}) {
    auto link = make_link(io.get_executor(), clock, url, "Doctor9");
    ASSERT_TRUE(link);
    std::optional<Status> st;
    (*link)->async_connect(1000, [&](Status s) { st = s; });
    run_until(io, [&] { return st.has_value(); });
    ASSERT_TRUE(st);
    ASSERT_FALSE(*st) << url;
    EXPECT_EQ(st->error().kind, ErrorKind::connect_failed) << st->error().describe();
    EXPECT_NE(st->error().message.find("Doctor9"), std::string::npos) << st->error().message;
  }
}

TEST(Link, BluetoothWithoutBluetoothIsAClearErrorNotACrash) {
  boost::asio::io_context io;
  Clock clock;
  auto link = make_link(io.get_executor(), clock, "bt://00:16:53:12:AD:91", "Rescuer");
  ASSERT_TRUE(link);
  std::optional<Status> st;
  (*link)->async_connect(500, [&](Status s) { st = s; });
  run_until(io, [&] { return st.has_value(); });
  ASSERT_TRUE(st);
  ASSERT_FALSE(*st) << "this machine is expected to have no Bluetooth adapter";
  const std::string& m = st->error().message;
  EXPECT_NE(m.find("Rescuer"), std::string::npos) << m;
  EXPECT_NE(m.find("bt://00:16:53:12:AD:91/1"), std::string::npos) << m;
  if (m.find("EAFNOSUPPORT") != std::string::npos) {
    EXPECT_NE(m.find("Bluetooth is not available"), std::string::npos) << m;
  }
  EXPECT_FALSE(make_listener(io.get_executor(), clock, "bt://00:16:53:12:AD:91"));
}

TEST(Link, FaultyLinkSplitsWritesAndDropsOnCue) {
  boost::asio::io_context io;
  Clock clock(50);
  auto links =
      make_memory_pair(io.get_executor(), io.get_executor(), clock);  // no structured binding:
  auto& a = links.first;                                              // clang 14 cannot capture one
  auto& b = links.second;
  LinkFaults faults;
  faults.split_max = 3;
  faults.drop_after_writes = 3;
  faults.delay_ms = 5;
  auto faulty = make_faulty_link(std::move(a), faults, io.get_executor(), clock);
  Bytes got, buffer(64);
  int reads = 0;
  bool ended = false;
  std::function<void()> read_more = [&] {
    b->async_read_some(buffer, [&](Result<std::size_t> r) {
      if (!r) {
        ended = true;
        return;
      }
      ++reads;
      got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(*r));
      read_more();
    });
  };
  read_more();
  std::vector<Status> results;
  for (int i = 0; i < 3; ++i) {
    faulty->async_write(Bytes(10, static_cast<std::uint8_t>(i)),
                        [&](Status st) { results.push_back(st); });
  }
  run_until(io, [&] { return results.size() == 3 && ended; });
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[0] && results[1]);
  EXPECT_FALSE(results[2]);
  EXPECT_TRUE(ended);
  EXPECT_EQ(got.size(), 20u);
}

}  // namespace
}  // namespace teamd::nxt
