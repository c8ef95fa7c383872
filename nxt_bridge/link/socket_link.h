// Internal to link/: the read/write/polite-close machinery shared by the socket backends
// (TCP and RFCOMM), templated on the Asio socket type. Include only from link .cpp files:
// it pulls in Asio. Not thread-safe; runs on the socket's executor.
#pragma once

#include <teamd/clock.h>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/buffer.hpp>
#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <deque>
#include <functional>
#include <memory>

#include "link/robot_link.h"

namespace teamd::nxt::detail {

// Turns an Asio/errno error of operation `op` into a bridge Error naming the robot.
using ErrorMapper = std::function<Error(const char* op, const boost::system::error_code&)>;

template <class Socket>
class SocketCore : public std::enable_shared_from_this<SocketCore<Socket>> {
 public:
  SocketCore(Socket s, const Clock& clock, ErrorMapper map)
      : socket(std::move(s)), timer(socket.get_executor()), clock(clock), map(std::move(map)) {}

  Socket socket;
  boost::asio::steady_timer timer;  // connect timeout, then close linger
  const Clock clock;  // a copy (same timeline): async handlers may outlive the owner's clock
  ErrorMapper map;
  bool closed = false;

  void read_some(std::span<std::uint8_t> buffer, RobotLink::ReadHandler handler) {
    if (closed) return post_error(std::move(handler), closed_error());
    socket.async_read_some(
        boost::asio::buffer(buffer.data(), buffer.size()),
        [self = this->shared_from_this(), handler = std::move(handler)](
            const boost::system::error_code& ec, std::size_t n) {
          if (!ec) return handler(n);
          if (self->closed) return handler(self->closed_error());
          if (ec == boost::asio::error::eof) {
            return handler(make_error(ErrorKind::end_of_stream, "the robot closed the connection"));
          }
          handler(self->map("read", ec));
        });
  }

  void write(std::vector<std::uint8_t> bytes, RobotLink::WriteHandler handler) {
    if (closed) return post_error(std::move(handler), closed_error());
    if (queued_bytes_ + bytes.size() > max_queued_write_bytes) {
      return post_error(std::move(handler), backlog_error(bytes.size()));
    }
    queued_bytes_ += bytes.size();
    queue_.push_back({std::move(bytes), std::move(handler)});
    if (!writing_) start_write();
  }

  // "robot NAME (URL): write queue full: ..." (the mapper supplies who).
  Error backlog_error(std::size_t more) const {
    Error e = map("write", boost::asio::error::no_buffer_space);
    const auto at = e.message.find("write: ");
    e.kind = ErrorKind::write_backlog;
    e.message = e.message.substr(0, at == std::string::npos ? 0 : at) +
                "write queue full: " + std::to_string(queued_bytes_) + " bytes waiting and " +
                std::to_string(more) + " more, limit " + std::to_string(max_queued_write_bytes) +
                " (the robot reads nothing)";
    return e;
  }

  void close_politely(double linger_ms, std::function<void()> done) {
    if (closed) {
      boost::asio::post(socket.get_executor(), std::move(done));
      return;
    }
    auto self = this->shared_from_this();
    // LeJOS: flush, 00 00, give the robot a moment to see it, then shut down and close.
    drained_ = [self, linger_ms, done = std::move(done)]() mutable {
      self->write({0x00, 0x00}, [self, linger_ms, done = std::move(done)](Status st) mutable {
        if (!st) {
          self->abort();
          return done();
        }
        self->timer.expires_after(self->clock.real_duration(linger_ms));
        self->timer.async_wait([self, done = std::move(done)](const boost::system::error_code&) {
          self->abort();
          done();
        });
      });
    };
    if (!writing_) std::exchange(drained_, nullptr)();
  }

  void abort() {
    if (closed) return;
    closed = true;
    boost::system::error_code ignored;
    socket.shutdown(Socket::shutdown_both, ignored);
    socket.close(ignored);
    timer.cancel();
  }

  Error closed_error() const { return make_error(ErrorKind::closed, "link closed"); }

  template <class Handler>
  void post_error(Handler handler, Error e) {
    boost::asio::post(socket.get_executor(),
                      [handler = std::move(handler), e = std::move(e)]() { handler(e); });
  }

 private:
  struct PendingWrite {
    std::vector<std::uint8_t> bytes;
    RobotLink::WriteHandler handler;
  };

  void start_write() {
    writing_ = true;
    boost::asio::async_write(
        socket, boost::asio::buffer(queue_.front().bytes),
        [self = this->shared_from_this()](const boost::system::error_code& ec, std::size_t) {
          PendingWrite done = std::move(self->queue_.front());
          self->queue_.pop_front();
          self->queued_bytes_ -= done.bytes.size();
          if (ec) {
            const Error e = self->closed ? self->closed_error() : self->map("write", ec);
            auto rest = std::move(self->queue_);
            self->queue_.clear();
            self->queued_bytes_ = 0;
            self->writing_ = false;
            if (done.handler) done.handler(e);
            for (auto& w : rest) {
              if (w.handler) w.handler(e);
            }
            if (self->drained_) std::exchange(self->drained_, nullptr)();
            return;
          }
          if (done.handler) done.handler(ok_status());
          if (!self->queue_.empty()) return self->start_write();
          self->writing_ = false;
          if (self->drained_) std::exchange(self->drained_, nullptr)();
        });
  }

  std::deque<PendingWrite> queue_;
  std::size_t queued_bytes_ = 0;  // of queue_, at most max_queued_write_bytes
  bool writing_ = false;
  std::function<void()> drained_;  // the rest of a polite close, once writes have drained
};

// RobotLink over a SocketCore; the backend supplies how to connect.
template <class Socket>
class SocketLink final : public RobotLink {
 public:
  using Core = SocketCore<Socket>;
  using Connector = std::function<void(std::shared_ptr<Core>, double, ConnectHandler)>;

  SocketLink(std::shared_ptr<Core> core, std::string url, Connector connector)
      : core_(std::move(core)), url_(std::move(url)), connector_(std::move(connector)) {}
  ~SocketLink() override { core_->abort(); }

  void async_connect(double timeout_ms, ConnectHandler handler) override {
    if (!connector_)
      return core_->post_error(std::move(handler),
                               make_error(ErrorKind::unsupported, "already connected"));
    connector_(core_, timeout_ms, std::move(handler));
  }
  void async_read_some(std::span<std::uint8_t> buffer, ReadHandler handler) override {
    core_->read_some(buffer, std::move(handler));
  }
  void async_write(std::vector<std::uint8_t> bytes, WriteHandler handler) override {
    core_->write(std::move(bytes), std::move(handler));
  }
  void async_close(double linger_ms, std::function<void()> done) override {
    core_->close_politely(linger_ms, std::move(done));
  }
  void abort() override { core_->abort(); }
  std::string url() const override { return url_; }

 private:
  std::shared_ptr<Core> core_;
  std::string url_;
  Connector connector_;
};

}  // namespace teamd::nxt::detail
