// RobotLink: one byte-stream connection to a robot, whatever carries it (RFCOMM, TCP,
// in-process, fault-injecting). Asynchronous; completions run on the executor the link was
// made with. Not thread-safe: one owner (a session's strand) calls it. A handler may run
// after the link object is gone (with ErrorKind::closed), so owners guard their own lifetime.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "wire/result.h"

namespace teamd::nxt {

// Bytes a socket link keeps queued for writing beyond what the kernel's socket buffer took.
// A peer that reads nothing (a robot flooding PINGs and never reading the PONGs) cannot make
// it grow further: the write that would pass it fails with ErrorKind::write_backlog, naming
// the robot, and the session resets the link. A real robot has at most 256 bytes in flight
// (its receive buffer), so this is never reached by one that reads (docs/reliability.md).
inline constexpr std::size_t max_queued_write_bytes = 256 * 1024;

class RobotLink {
 public:
  using ConnectHandler = std::function<void(Status)>;
  // At least one byte read, or an error (end_of_stream when the peer closed).
  using ReadHandler = std::function<void(Result<std::size_t>)>;
  using WriteHandler = std::function<void(Status)>;

  virtual ~RobotLink() = default;

  // Client side: connect within `timeout_ms` of mission time. Accepted links start connected.
  virtual void async_connect(double timeout_ms, ConnectHandler handler) = 0;
  // One read at a time; `buffer` must stay valid until the handler runs.
  virtual void async_read_some(std::span<std::uint8_t> buffer, ReadHandler handler) = 0;
  // Writes all of `bytes`; writes queue up and go out in order.
  virtual void async_write(std::vector<std::uint8_t> bytes, WriteHandler handler) = 0;
  // The polite LeJOS close: let queued writes drain, send 00 00, wait `linger_ms` (mission
  // time) for the peer, shut down, close. `done` runs once the socket is closed.
  virtual void async_close(double linger_ms, std::function<void()> done) = 0;
  // Closes now; pending operations complete with ErrorKind::closed.
  virtual void abort() = 0;
  // The URL this link talks to, e.g. "tcp://127.0.0.1:5555".
  virtual std::string url() const = 0;
};

// Server side: hands out accepted links one by one (the fake NXT).
class LinkListener {
 public:
  using AcceptHandler = std::function<void(Result<std::unique_ptr<RobotLink>>)>;
  virtual ~LinkListener() = default;
  // One accept at a time. close() may abandon a pending accept without calling it.
  virtual void async_accept(AcceptHandler handler) = 0;
  // The URL clients connect to (with the port actually bound).
  virtual std::string url() const = 0;
  virtual void close() = 0;
};

}  // namespace teamd::nxt
