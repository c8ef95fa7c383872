// Test helper: a TCP proxy on a loopback port in front of another (the broker), whose
// connections can be delayed (each chunk held for a while), stalled (nothing forwarded)
// and cut (every connection closed; new ones accepted). One thread, poll().
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace teamd::transport_testing {

class FlakyProxy {
 public:
  explicit FlakyProxy(int target_port) : target_port_(target_port) {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(listener_, 8);
    socklen_t len = sizeof a;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~FlakyProxy() {
    done_ = true;
    thread_.join();
    for (auto& p : pairs_) close_pair(p);
    ::close(listener_);
  }
  int port() const { return port_; }
  std::string url() const { return "mqtt://127.0.0.1:" + std::to_string(port_); }
  void delay(int ms) { delay_ms_ = ms; }
  void stall(bool on) {
    if (on && !stalled_) ++stalls_;
    stalled_ = on;
  }
  void cut() { cut_ = true; }
  int connections() const { return accepted_; }
  int cuts() const { return cuts_done_; }
  int stalls() const { return stalls_; }
  // Chunks forwarded late (read while a delay was set).
  int delayed_chunks() const { return delayed_chunks_; }

 private:
  struct Chunk {
    std::chrono::steady_clock::time_point due;
    std::string bytes;
  };
  struct Pair {
    int client = -1, upstream = -1;
    std::deque<Chunk> to_upstream, to_client;
  };

  static void close_pair(Pair& p) {
    if (p.client >= 0) ::close(p.client);
    if (p.upstream >= 0) ::close(p.upstream);
    p.client = p.upstream = -1;
  }

  int connect_upstream() const {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(target_port_));
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      return -1;
    }
    return fd;
  }

  // Reads what `from` has into `queue`, due after the delay; false when it closed.
  bool pull(int from, std::deque<Chunk>& queue) {
    char buffer[16384];
    const ssize_t n = ::read(from, buffer, sizeof buffer);
    if (n <= 0) return false;
    if (delay_ms_ > 0) ++delayed_chunks_;
    queue.push_back(
        Chunk{std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms_.load()),
              std::string(buffer, static_cast<std::size_t>(n))});
    return true;
  }
  static bool push(int to, std::deque<Chunk>& queue) {
    const auto now = std::chrono::steady_clock::now();
    while (!queue.empty() && queue.front().due <= now) {
      const std::string& b = queue.front().bytes;
      std::size_t off = 0;
      while (off < b.size()) {
        const ssize_t w = ::write(to, b.data() + off, b.size() - off);
        if (w <= 0) return false;
        off += static_cast<std::size_t>(w);
      }
      queue.pop_front();
    }
    return true;
  }

  void run() {
    while (!done_) {
      if (cut_.exchange(false)) {
        for (auto& p : pairs_) close_pair(p);
        pairs_.clear();
        ++cuts_done_;
      }
      std::vector<pollfd> fds{{listener_, POLLIN, 0}};
      if (!stalled_)
        for (auto& p : pairs_) {
          fds.push_back({p.client, POLLIN, 0});
          fds.push_back({p.upstream, POLLIN, 0});
        }
      ::poll(fds.data(), fds.size(), 5);
      if (fds[0].revents & POLLIN) {
        const int client = ::accept(listener_, nullptr, nullptr);
        if (client >= 0) {
          const int upstream = connect_upstream();
          if (upstream < 0) {
            ::close(client);
          } else {
            pairs_.push_back(Pair{client, upstream, {}, {}});
            ++accepted_;
          }
        }
      }
      if (stalled_) continue;
      for (std::size_t i = 0; i < pairs_.size(); ++i) {
        Pair& p = pairs_[i];
        if (1 + 2 * i + 1 >= fds.size()) break;  // accepted in this round
        bool ok = true;
        if (fds[1 + 2 * i].revents & (POLLIN | POLLHUP | POLLERR))
          ok = pull(p.client, p.to_upstream);
        if (ok && (fds[2 + 2 * i].revents & (POLLIN | POLLHUP | POLLERR)))
          ok = pull(p.upstream, p.to_client);
        ok = ok && push(p.upstream, p.to_upstream) && push(p.client, p.to_client);
        if (!ok) close_pair(p);
      }
      std::erase_if(pairs_, [](const Pair& p) { return p.client < 0; });
    }
  }

  int target_port_, port_ = 0, listener_ = -1;
  std::atomic<int> delay_ms_{0}, accepted_{0}, cuts_done_{0}, stalls_{0}, delayed_chunks_{0};
  std::atomic<bool> stalled_{false}, cut_{false}, done_{false};
  std::vector<Pair> pairs_;
  std::thread thread_;
};

}  // namespace teamd::transport_testing
