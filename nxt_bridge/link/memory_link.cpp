// In-process links: a pipe of two directions, each a byte queue with one pending reader.
#include "link/memory_link.h"

#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>

namespace teamd::nxt {
namespace {

namespace asio = boost::asio;

struct Direction {
  std::deque<std::uint8_t> bytes;
  bool writer_closed = false;  // the writer is gone: EOF once `bytes` drains
  bool reader_closed = false;  // the reader is gone: writes fail
  std::span<std::uint8_t> buffer;
  RobotLink::ReadHandler reader;
  asio::any_io_executor reader_executor;
};

struct Pipe {
  std::mutex mutex;
  Direction dir[2];
};

// Completes the pending reader of `d` if it can. Caller holds the pipe's mutex.
void serve_reader(Direction& d) {
  if (!d.reader) return;
  if (!d.bytes.empty()) {
    const std::size_t n = std::min(d.buffer.size(), d.bytes.size());
    std::copy_n(d.bytes.begin(), n, d.buffer.begin());
    d.bytes.erase(d.bytes.begin(), d.bytes.begin() + static_cast<std::ptrdiff_t>(n));
    asio::post(d.reader_executor, [h = std::exchange(d.reader, nullptr), n]() { h(n); });
  } else if (d.writer_closed || d.reader_closed) {
    const Error e = d.reader_closed
                        ? make_error(ErrorKind::closed, "link closed")
                        : make_error(ErrorKind::end_of_stream, "the peer closed the connection");
    asio::post(d.reader_executor, [h = std::exchange(d.reader, nullptr), e]() { h(e); });
  }
}

class MemoryEnd final : public RobotLink {
 public:
  MemoryEnd(std::shared_ptr<Pipe> pipe, int side, asio::any_io_executor ex, const Clock& clock,
            std::string url)
      : pipe_(std::move(pipe)),
        side_(side),
        ex_(std::move(ex)),
        clock_(clock),
        url_(std::move(url)),
        timer_(std::make_shared<asio::steady_timer>(ex_)) {}
  ~MemoryEnd() override { abort(); }

  // Client ends only: connecting offers the other end of our pipe to the listener.
  std::function<Status(std::shared_ptr<Pipe>)> connector;

  void async_connect(double, ConnectHandler handler) override {
    Status st =
        connector ? connector(pipe_) : make_error(ErrorKind::unsupported, "already connected");
    connector = nullptr;
    asio::post(ex_, [handler = std::move(handler), st]() { handler(st); });
  }
  void async_read_some(std::span<std::uint8_t> buffer, ReadHandler handler) override {
    std::lock_guard lock(pipe_->mutex);
    Direction& d = pipe_->dir[side_];
    d.buffer = buffer;
    d.reader = std::move(handler);
    d.reader_executor = ex_;
    serve_reader(d);
  }
  void async_write(std::vector<std::uint8_t> bytes, WriteHandler handler) override {
    Status st = ok_status();
    {
      std::lock_guard lock(pipe_->mutex);
      Direction& d = pipe_->dir[1 - side_];
      if (d.writer_closed) {
        st = make_error(ErrorKind::closed, "link closed");
      } else if (d.reader_closed) {
        st = make_error(ErrorKind::io, "connection reset by the peer");
      } else {
        d.bytes.insert(d.bytes.end(), bytes.begin(), bytes.end());
        serve_reader(d);
      }
    }
    if (handler) asio::post(ex_, [handler = std::move(handler), st]() { handler(st); });
  }
  void async_close(double linger_ms, std::function<void()> done) override {
    async_write({0x00, 0x00}, nullptr);
    timer_->expires_after(clock_.real_duration(linger_ms));
    timer_->async_wait(
        [pipe = pipe_, side = side_, done = std::move(done)](const boost::system::error_code&) {
          close_pipe(*pipe, side);
          done();
        });
  }
  void abort() override {
    timer_->cancel();
    close_pipe(*pipe_, side_);
  }
  std::string url() const override { return url_; }

 private:
  static void close_pipe(Pipe& pipe, int side) {
    std::lock_guard lock(pipe.mutex);
    pipe.dir[side].reader_closed = true;
    pipe.dir[1 - side].writer_closed = true;
    serve_reader(pipe.dir[side]);
    serve_reader(pipe.dir[1 - side]);
  }

  std::shared_ptr<Pipe> pipe_;
  int side_;
  asio::any_io_executor ex_;
  const Clock clock_;  // a copy (same timeline): async handlers may outlive the owner's clock
  std::string url_;
  std::shared_ptr<asio::steady_timer> timer_;
};

// What a listener shares with the registry: pending connections and one pending accept.
struct ListenerState {
  std::mutex mutex;
  std::deque<std::unique_ptr<RobotLink>> backlog;
  LinkListener::AcceptHandler acceptor;
  asio::any_io_executor executor;
  bool closed = false;

  void deliver_locked() {
    if (!acceptor || backlog.empty()) return;
    auto link = std::move(backlog.front());
    backlog.pop_front();
    // std::function needs a copyable handler: the move-only link rides in a shared holder.
    auto holder = std::make_shared<std::unique_ptr<RobotLink>>(std::move(link));
    asio::post(executor,
               [h = std::exchange(acceptor, nullptr), holder]() { h(std::move(*holder)); });
  }
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::weak_ptr<ListenerState>> listeners;
  static Registry& instance() {
    static Registry r;
    return r;
  }
};

class MemoryListener final : public LinkListener {
 public:
  MemoryListener(std::shared_ptr<ListenerState> state, std::string name)
      : state_(std::move(state)), name_(std::move(name)) {}
  ~MemoryListener() override { close(); }
  void async_accept(AcceptHandler handler) override {
    std::lock_guard lock(state_->mutex);
    if (state_->closed) {
      asio::post(state_->executor, [h = std::move(handler)]() {
        h(make_error(ErrorKind::closed, "listener closed"));
      });
      return;
    }
    state_->acceptor = std::move(handler);
    state_->deliver_locked();
  }
  std::string url() const override { return "mem://" + name_; }
  void close() override {
    {
      std::lock_guard lock(Registry::instance().mutex);
      auto it = Registry::instance().listeners.find(name_);
      if (it != Registry::instance().listeners.end() && it->second.lock() == state_) {
        Registry::instance().listeners.erase(it);
      }
    }
    std::lock_guard lock(state_->mutex);
    state_->closed = true;
    state_->backlog.clear();
    // A pending accept is abandoned, not completed: the listener may be closing because its
    // io_context is going away, and nothing may be posted there any more.
    state_->acceptor = nullptr;
  }

 private:
  std::shared_ptr<ListenerState> state_;
  std::string name_;
};

}  // namespace

Result<std::unique_ptr<LinkListener>> make_memory_listener(const asio::any_io_executor& executor,
                                                           const Clock&, std::string name) {
  auto& registry = Registry::instance();
  std::lock_guard lock(registry.mutex);
  auto& slot = registry.listeners[name];
  if (slot.lock()) {
    return make_error(ErrorKind::bad_address, "mem://" + name + " is already listened on");
  }
  auto state = std::make_shared<ListenerState>();
  state->executor = executor;
  slot = state;
  return std::unique_ptr<LinkListener>(std::make_unique<MemoryListener>(state, std::move(name)));
}

std::unique_ptr<RobotLink> make_memory_link(const asio::any_io_executor& executor,
                                            const Clock& clock, std::string name,
                                            std::string robot) {
  const std::string url = "mem://" + name;
  auto link = std::make_unique<MemoryEnd>(std::make_shared<Pipe>(), 0, executor, clock, url);
  link->connector = [name, robot, url, &clock](std::shared_ptr<Pipe> pipe) -> Status {
    std::shared_ptr<ListenerState> state;
    {
      auto& registry = Registry::instance();
      std::lock_guard lock(registry.mutex);
      auto it = registry.listeners.find(name);
      if (it != registry.listeners.end()) state = it->second.lock();
    }
    if (!state) {
      return make_error(ErrorKind::connect_failed,
                        "robot " + robot + " (" + url +
                            "): connection refused (no in-process robot listens there)");
    }
    std::lock_guard lock(state->mutex);
    if (state->closed)
      return make_error(ErrorKind::connect_failed,
                        "robot " + robot + " (" + url + "): connection refused");
    // Like a TCP backlog: the connection is made now, the robot takes it when it accepts.
    state->backlog.push_back(
        std::make_unique<MemoryEnd>(pipe, 1, state->executor, clock, url + "#peer"));
    state->deliver_locked();
    return ok_status();
  };
  return link;
}

std::pair<std::unique_ptr<RobotLink>, std::unique_ptr<RobotLink>> make_memory_pair(
    const asio::any_io_executor& a, const asio::any_io_executor& b, const Clock& clock) {
  auto pipe = std::make_shared<Pipe>();
  return {std::make_unique<MemoryEnd>(pipe, 0, a, clock, "mem://pair#0"),
          std::make_unique<MemoryEnd>(pipe, 1, b, clock, "mem://pair#1")};
}

}  // namespace teamd::nxt
