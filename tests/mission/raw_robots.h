// Test helpers: misbehaving robots written with raw sockets on 127.0.0.1 (teamd profile), for
// the mission and soak tests. OneShotRobot comes back on a killed fake's port only to say
// HELLO and one bad frame, then never again; PingFlooder floods PINGs and reads nothing;
// ScriptedRobot follows a timetable of connections (when to say HELLO, when to hang up).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "wire/message_codec.h"

namespace teamd::mission_testing {

// Listens on `port` (the killed fake's), answers one connection with HELLO and a bad frame,
// then closes it and the listener: connections are refused from then on.
class OneShotRobot {
 public:
  explicit OneShotRobot(int port, std::string name) : name_(std::move(name)) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && ::listen(fd_, 1) == 0;
    if (ok_) thread_ = std::thread([this] { serve(); });
  }
  ~OneShotRobot() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return ok_; }
  bool served() const { return served_.load(); }

 private:
  void serve() {
    pollfd l{fd_, POLLIN, 0};
    while (!quit_ && ::poll(&l, 1, 50) == 0) {
    }
    if (quit_) return;
    const int link = ::accept(fd_, nullptr, nullptr);
    ::close(std::exchange(fd_, -1));  // never comes back
    if (link < 0) return;
    std::vector<std::uint8_t> out;
    nxt::encode_message("HELLO " + name_ + " doctor 1 99", nxt::robot_max_payload, out);
    nxt::encode_message("FLY 1", nxt::robot_max_payload, out);
    (void)::send(link, out.data(), out.size(), MSG_NOSIGNAL);
    served_ = true;
    ::usleep(100 * 1000);
    ::close(link);
  }

  std::string name_;
  int fd_ = -1;
  bool ok_ = false;
  std::thread thread_;
  std::atomic<bool> quit_{false}, served_{false};
};

// Accepts connections one after another; on each says HELLO, then writes PINGs as fast as
// the socket takes them and never reads (so the PONGs pile up on teamd's side).
class PingFlooder {
 public:
  PingFlooder() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    const int small = 4096;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 4) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      return;
    url_ = "tcp://127.0.0.1:" + std::to_string(ntohs(a.sin_port));
    thread_ = std::thread([this] { serve(); });
  }
  ~PingFlooder() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    ::close(fd_);
  }
  const std::string& url() const { return url_; }
  long connections() const { return connections_.load(); }

 private:
  void serve() {
    std::vector<std::uint8_t> batch;
    nxt::encode_message("HELLO Flooder doctor 1 3", nxt::robot_max_payload, batch);
    for (int i = 0; i < 200; ++i)
      nxt::encode_message("PING " + std::to_string(i), nxt::robot_max_payload, batch);
    while (!quit_) {
      pollfd l{fd_, POLLIN, 0};
      if (::poll(&l, 1, 50) <= 0) continue;
      const int link = ::accept(fd_, nullptr, nullptr);
      if (link < 0) continue;
      ++connections_;
      std::size_t written = 0;
      while (!quit_) {
        pollfd p{link, POLLOUT, 0};
        if (::poll(&p, 1, 100) < 0 || (p.revents & (POLLERR | POLLHUP))) break;
        if (!(p.revents & POLLOUT)) continue;
        const ssize_t n =
            ::send(link, batch.data() + written, batch.size() - written, MSG_NOSIGNAL);
        if (n <= 0) break;
        written = (written + static_cast<std::size_t>(n)) % batch.size();
      }
      ::close(link);
    }
  }
  int fd_ = -1;
  std::string url_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::atomic<long> connections_{0};
};

// Accepts connections one after another and plays one Visit per connection: HELLO at
// `hello_ms` after the first hang-up (or at once, before it), then keeps the link (reading
// what teamd writes, a PING every 300 ms so teamd's heartbeat hears it) until `close_ms` after
// the first hang-up, then closes. The first visit's close_ms counts from its HELLO; that
// close is the first hang-up (t0). A negative close_ms keeps the link until the end. After
// the last visit the listener closes: connections are refused from then on.
class ScriptedRobot {
 public:
  struct Visit {
    double hello_ms = 0, close_ms = -1;
  };
  ScriptedRobot(std::string name, std::vector<Visit> visits)
      : name_(std::move(name)), visits_(std::move(visits)) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 4) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      return;
    url_ = "tcp://127.0.0.1:" + std::to_string(ntohs(a.sin_port));
    thread_ = std::thread([this] { serve(); });
  }
  ~ScriptedRobot() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  const std::string& url() const { return url_; }
  int visits_played() const { return played_.load(); }

 private:
  using Clock = std::chrono::steady_clock;
  double since_t0_ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0_).count();
  }
  void serve() {
    for (std::size_t i = 0; i < visits_.size() && !quit_; ++i) {
      pollfd l{fd_, POLLIN, 0};
      while (!quit_ && ::poll(&l, 1, 20) == 0) {
      }
      if (quit_) return;
      const int link = ::accept(fd_, nullptr, nullptr);
      if (link < 0) return;
      if (i + 1 == visits_.size()) ::close(std::exchange(fd_, -1));  // never again after this one
      const Visit v = visits_[i];
      const auto due = [&](double ms) { return i == 0 ? false : since_t0_ms() >= ms; };
      while (!quit_ && i > 0 && !due(v.hello_ms)) drain(link, 10);
      send(link, "HELLO " + name_ + " doctor 1 7");
      ++played_;
      const auto hello = Clock::now();
      auto ping = Clock::now();
      int n = 0;
      for (;;) {
        if (quit_) break;
        if (i == 0 && v.close_ms >= 0 &&
            std::chrono::duration<double, std::milli>(Clock::now() - hello).count() >= v.close_ms) {
          t0_ = Clock::now();
          break;
        }
        if (i > 0 && v.close_ms >= 0 && due(v.close_ms)) break;
        if (Clock::now() - ping >= std::chrono::milliseconds(300)) {
          send(link, "PING " + std::to_string(++n));
          ping = Clock::now();
        }
        if (!drain(link, 10)) break;
      }
      ::close(link);
    }
  }
  // Reads and drops what teamd wrote, waiting up to `ms`; false when teamd closed the link.
  static bool drain(int link, int ms) {
    pollfd p{link, POLLIN, 0};
    if (::poll(&p, 1, ms) <= 0) return true;
    char buf[512];
    return ::recv(link, buf, sizeof buf, 0) > 0;
  }
  static void send(int link, const std::string& text) {
    std::vector<std::uint8_t> out;
    nxt::encode_message(text, nxt::robot_max_payload, out);
    (void)::send(link, out.data(), out.size(), MSG_NOSIGNAL);
  }

  std::string name_;
  std::vector<Visit> visits_;
  int fd_ = -1;
  std::string url_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::atomic<int> played_{0};
  Clock::time_point t0_ = Clock::now();
};

}  // namespace teamd::mission_testing
