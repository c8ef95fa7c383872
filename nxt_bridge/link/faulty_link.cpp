// Fault injection around any link.
#include "link/faulty_link.h"

#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <deque>
#include <random>
#include <utility>

namespace teamd::nxt {
namespace {

namespace asio = boost::asio;

struct Pending {
  std::vector<std::uint8_t> bytes;
  RobotLink::WriteHandler handler;
};

// Shared with handlers so they stay valid after the wrapper is destroyed: a delay timer's
// handler may already be queued when the link is aborted or destroyed (cancel() cannot take
// it back), so it touches only this state, never the wrapper (issue 14: fake-nxt died of a
// double free and std::bad_function_call under delay_ms with drops).
struct State {
  std::unique_ptr<RobotLink> inner;
  LinkFaults faults;
  std::mt19937_64 rng;
  std::size_t writes = 0;
  bool dropped = false;
  bool aborted = false;
  std::deque<Pending> delayed;  // writes waiting for their delay, in order

  bool chance(double p) { return p > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < p; }
  Error drop(const char* where) {
    dropped = true;
    inner->abort();
    return make_error(ErrorKind::io, std::string("injected link drop on ") + where);
  }
};

class FaultyLink final : public RobotLink {
 public:
  FaultyLink(std::unique_ptr<RobotLink> inner, LinkFaults faults, asio::any_io_executor ex,
             const Clock& clock)
      : state_(std::make_shared<State>()),
        ex_(std::move(ex)),
        clock_(clock),
        timer_(std::make_shared<asio::steady_timer>(ex_)) {
    state_->inner = std::move(inner);
    state_->faults = faults;
    state_->rng.seed(faults.seed);
  }
  ~FaultyLink() override { abort(); }

  void async_connect(double timeout_ms, ConnectHandler handler) override {
    state_->inner->async_connect(timeout_ms, std::move(handler));
  }
  void async_read_some(std::span<std::uint8_t> buffer, ReadHandler handler) override {
    state_->inner->async_read_some(
        buffer, [s = state_, handler = std::move(handler)](Result<std::size_t> r) {
          if (r && s->chance(s->faults.drop_per_read)) return handler(s->drop("read"));
          handler(std::move(r));
        });
  }
  void async_write(std::vector<std::uint8_t> bytes, WriteHandler handler) override {
    auto s = state_;
    if (s->faults.delay_ms > 0) {
      if (s->aborted)
        return post(ex_, std::move(handler), make_error(ErrorKind::closed, "link closed"));
      // Delayed writes keep their order: each waits behind the one before it.
      s->delayed.push_back({std::move(bytes), std::move(handler)});
      if (s->delayed.size() == 1) start_delay(s, timer_, ex_, clock_);
      return;
    }
    send(s, ex_, std::move(bytes), std::move(handler));
  }
  void async_close(double linger_ms, std::function<void()> done) override {
    state_->inner->async_close(linger_ms, std::move(done));
  }
  void abort() override {
    timer_->cancel();
    state_->aborted = true;
    // The delayed writes complete as the inner link's pending ones do: closed.
    for (auto& p : std::exchange(state_->delayed, {})) {
      post(ex_, std::move(p.handler), make_error(ErrorKind::closed, "link closed"));
    }
    state_->inner->abort();
  }
  std::string url() const override { return state_->inner->url(); }

 private:
  // Faults are decided when a write goes out, so delayed writes drop in order too.
  static void send(const std::shared_ptr<State>& s, const asio::any_io_executor& ex,
                   std::vector<std::uint8_t> bytes, WriteHandler handler) {
    ++s->writes;
    if (s->dropped)
      return post(ex, std::move(handler), make_error(ErrorKind::closed, "link dropped"));
    if ((s->faults.drop_after_writes && s->writes >= s->faults.drop_after_writes) ||
        s->chance(s->faults.drop_per_write)) {
      return post(ex, std::move(handler), s->drop("write"));
    }
    if (s->faults.split_max == 0 || bytes.size() <= 1) {
      return s->inner->async_write(std::move(bytes), std::move(handler));
    }
    std::uniform_int_distribution<std::size_t> piece(1, s->faults.split_max);
    for (std::size_t at = 0; at < bytes.size();) {
      const std::size_t n = std::min(piece(s->rng), bytes.size() - at);
      std::vector<std::uint8_t> part(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                                     bytes.begin() + static_cast<std::ptrdiff_t>(at + n));
      at += n;
      s->inner->async_write(std::move(part),
                            at == bytes.size() ? std::move(handler) : WriteHandler{});
    }
  }

  // No `this`: the wrapper may be gone when the handler runs.
  static void start_delay(std::shared_ptr<State> s, std::shared_ptr<asio::steady_timer> timer,
                          asio::any_io_executor ex, Clock clock) {
    timer->expires_after(clock.real_duration(s->faults.delay_ms));
    timer->async_wait([s, timer, ex, clock](const boost::system::error_code& ec) {
      if (ec || s->aborted || s->delayed.empty()) return;  // abort() completed the rest
      Pending p = std::move(s->delayed.front());
      s->delayed.pop_front();
      send(s, ex, std::move(p.bytes), std::move(p.handler));
      if (!s->delayed.empty() && !s->aborted) start_delay(s, timer, ex, clock);
    });
  }

  static void post(const asio::any_io_executor& ex, WriteHandler handler, Error e) {
    if (handler) asio::post(ex, [handler = std::move(handler), e]() { handler(e); });
  }

  std::shared_ptr<State> state_;
  asio::any_io_executor ex_;
  const Clock clock_;  // a copy (same timeline): async handlers may outlive the owner's clock
  std::shared_ptr<asio::steady_timer> timer_;
};

}  // namespace

std::unique_ptr<RobotLink> make_faulty_link(std::unique_ptr<RobotLink> inner, LinkFaults faults,
                                            const asio::any_io_executor& executor,
                                            const Clock& clock) {
  return std::make_unique<FaultyLink>(std::move(inner), faults, executor, clock);
}

}  // namespace teamd::nxt
