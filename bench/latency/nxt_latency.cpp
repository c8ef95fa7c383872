// nxt_latency: benchmark 9 (reaction latency). A minimal teamd-profile robot on a loopback
// TCP port: after the bridge's HELLO it sends BUMP, waits until the bound agent's reacting
// command (CMD id BEEP) is on the socket, answers ACK and DONE, and repeats; then prints
// the p50, p99 and max of the BUMP-written to CMD-read times.
//   nxt_latency --listen tcp://127.0.0.1:PORT [--events N] [--gap-us US] [--name NAME] [--slow-us
//   US]
// Prints "listening on tcp://127.0.0.1:PORT" first (PORT 0 picks one), serves one
// connection, and ends with "latency events N p50_us X p99_us Y max_us Z" once N events
// were timed (or an error on stderr, exit status 1). Heartbeats (PING) are answered.
// --slow-us lists on stderr each event slower than US: its number, latency and when BUMP
// was sent (CLOCK_MONOTONIC ms, the clock of `perf record -k mono`), to find what delayed it.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "wire/mutf8.h"
#include "wire/packet.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace teamd::nxt;

class Socket {
 public:
  explicit Socket(int fd = -1) : fd_(fd) {}
  Socket(Socket&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  Socket& operator=(Socket&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket() {
    if (fd_ >= 0) ::close(fd_);
  }
  int fd() const { return fd_; }

 private:
  int fd_;
};

int fail(const std::string& why) {
  std::fprintf(stderr, "nxt_latency: %s\n", why.c_str());
  return 1;
}

// The robot's side of one connection: PACKET framing and writeUTF, one message per flush.
class Link {
 public:
  explicit Link(Socket socket) : socket_(std::move(socket)), decoder_(pc_max_payload) {}

  bool send(const std::string& text) {
    std::vector<std::uint8_t> utf, out;
    if (!write_utf(text, utf) || !append_packets(utf, robot_max_payload, out)) return false;
    std::size_t at = 0;
    while (at < out.size()) {
      const ssize_t n = ::send(socket_.fd(), out.data() + at, out.size() - at, MSG_NOSIGNAL);
      if (n <= 0) return false;
      at += static_cast<std::size_t>(n);
    }
    return true;
  }

  // The next message; empty when the link closed or broke (`error` says which).
  std::string receive(std::string& error) {
    for (;;) {
      auto read = read_utf(stream_);
      if (!read) {
        error = "bad input from teamd: " + read.error().message;
        return {};
      }
      if (*read) {
        std::string text = std::move((*read)->text);
        stream_.erase(stream_.begin(),
                      stream_.begin() + static_cast<std::ptrdiff_t>((*read)->consumed));
        return text;
      }
      if (decoder_.end_of_stream()) {
        error = "teamd closed the link";
        return {};
      }
      std::uint8_t buffer[4096];
      const ssize_t n = ::recv(socket_.fd(), buffer, sizeof buffer, 0);
      if (n <= 0) {
        error =
            n == 0 ? "teamd closed the connection" : std::string("recv: ") + std::strerror(errno);
        return {};
      }
      if (!decoder_.feed({buffer, static_cast<std::size_t>(n)}, stream_)) {
        error = "bad packet from teamd";
        return {};
      }
    }
  }

 private:
  Socket socket_;
  PacketDecoder decoder_;
  std::vector<std::uint8_t> stream_;
};

bool starts_with(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

double percentile(const std::vector<double>& sorted, double p) {
  const std::size_t i =
      std::min(sorted.size() - 1, static_cast<std::size_t>(p * static_cast<double>(sorted.size())));
  return sorted[i];
}

}  // namespace

int main(int argc, char** argv) {
  std::string listen = "tcp://127.0.0.1:0", name = "Reflex";
  long events = 10000, gap_us = 200, slow_us = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i], value = argv[i + 1];
    if (arg == "--listen")
      listen = value;
    else if (arg == "--events")
      events = std::atol(value.c_str());
    else if (arg == "--gap-us")
      gap_us = std::atol(value.c_str());
    else if (arg == "--name")
      name = value;
    else if (arg == "--slow-us")
      slow_us = std::atol(value.c_str());
    else
      return fail("unknown option " + arg);
  }
  const std::string prefix = "tcp://127.0.0.1:";
  if (!starts_with(listen, prefix.c_str()) || events < 1)
    return fail("usage: nxt_latency --listen tcp://127.0.0.1:PORT [--events N] [--gap-us US]");
  const int port = std::atoi(listen.c_str() + prefix.size());

  Socket server(::socket(AF_INET, SOCK_STREAM, 0));
  const int yes = 1;
  ::setsockopt(server.fd(), SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(server.fd(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(server.fd(), 1) != 0)
    return fail(std::string("cannot listen: ") + std::strerror(errno));
  socklen_t length = sizeof address;
  ::getsockname(server.fd(), reinterpret_cast<sockaddr*>(&address), &length);
  std::printf("listening on tcp://127.0.0.1:%d\n", ntohs(address.sin_port));
  std::fflush(stdout);

  Socket connection(::accept(server.fd(), nullptr, nullptr));
  if (connection.fd() < 0) return fail(std::string("accept: ") + std::strerror(errno));
  ::setsockopt(connection.fd(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  Link link(std::move(connection));
  std::string error;

  // The bridge speaks first; its HELLO is answered with the robot's.
  for (std::string message = link.receive(error); !starts_with(message, "HELLO");
       message = link.receive(error))
    if (message.empty()) return fail("no HELLO: " + error);
  if (!link.send("HELLO " + name + " doctor 1 1")) return fail("cannot send HELLO");

  std::vector<double> latencies_us;
  latencies_us.reserve(static_cast<std::size_t>(events));
  while (static_cast<long>(latencies_us.size()) < events) {
    std::this_thread::sleep_for(std::chrono::microseconds(gap_us));
    timespec sent_mono{};
    if (slow_us > 0) ::clock_gettime(CLOCK_MONOTONIC, &sent_mono);
    const Clock::time_point sent = Clock::now();
    if (!link.send("BUMP")) return fail("cannot send BUMP");
    for (;;) {
      std::string message = link.receive(error);
      if (message.empty())
        return fail(error + " after " + std::to_string(latencies_us.size()) + " events");
      if (starts_with(message, "PING ")) {
        link.send("PONG " + message.substr(5));
        continue;
      }
      if (!starts_with(message, "CMD ")) continue;
      const Clock::time_point received = Clock::now();
      const std::string id = message.substr(4, message.find(' ', 4) - 4);
      if (message.find(" BEEP") == std::string::npos) {
        link.send("ACK " + id);
        link.send("DONE " + id);
        continue;
      }
      latencies_us.push_back(std::chrono::duration<double, std::micro>(received - sent).count());
      if (slow_us > 0 && latencies_us.back() > static_cast<double>(slow_us))
        std::fprintf(stderr, "slow event %zu: %.0f us, sent at %.3f ms\n", latencies_us.size(),
                     latencies_us.back(),
                     static_cast<double>(sent_mono.tv_sec) * 1e3 +
                         static_cast<double>(sent_mono.tv_nsec) / 1e6);
      link.send("ACK " + id);
      link.send("DONE " + id);
      break;
    }
  }
  std::vector<double> sorted = latencies_us;
  std::sort(sorted.begin(), sorted.end());
  std::printf("latency events %zu p50_us %.1f p99_us %.1f max_us %.1f\n", sorted.size(),
              percentile(sorted, 0.50), percentile(sorted, 0.99), sorted.back());
  std::fflush(stdout);
  // Stay on the link until teamd closes it (its agent stops the MAS after the last event).
  for (std::string message = link.receive(error); !message.empty(); message = link.receive(error))
    if (starts_with(message, "PING ")) link.send("PONG " + message.substr(5));
  return 0;
}
