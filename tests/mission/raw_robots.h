// Test helpers: misbehaving robots written with raw sockets on 127.0.0.1 (teamd profile), for
// the mission and soak tests. OneShotRobot comes back on a killed fake's port only to say
// HELLO and one bad frame, then never again; PingFlooder floods PINGs and reads nothing.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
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
    for (int i = 0; i < 200; ++i) nxt::encode_message("PING " + std::to_string(i), nxt::robot_max_payload, batch);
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
        const ssize_t n = ::send(link, batch.data() + written, batch.size() - written, MSG_NOSIGNAL);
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

}  // namespace teamd::mission_testing
