// Errors as values for the NXT bridge: `Error` (a kind, a message, the offending bytes) and
// `Result<T>`, a small std::expected stand-in. Plain values; no exceptions on hot paths.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace teamd::nxt {

enum class ErrorKind : std::uint8_t {
  truncated,          // input ended inside a character, a message or a packet
  overlong,           // a non-shortest modified UTF-8 form (other than C0 80 for U+0000)
  invalid_byte,       // a byte that cannot start or continue a character
  lone_continuation,  // 10xxxxxx where a character should start
  too_long,           // more than 65535 encoded bytes in one writeUTF string
  invalid_text,       // the UTF-8 handed to the encoder is not valid UTF-8
  oversize_packet,    // a packet header announcing more than the peer may send
  end_of_stream,      // the peer sent 00 00 (or closed)
  malformed_message,  // a known message with bad fields
  unknown_message,    // a message no profile rule matches
  unsupported,        // the profile or backend cannot do this
  bad_address,        // a robot URL we cannot parse
  connect_failed,
  timeout,
  io,             // a socket error after connecting
  closed,         // the link or session was closed on purpose
  write_backlog,  // the peer reads nothing: the link's write queue is full
};

const char* error_kind_name(ErrorKind kind);

struct Error {
  ErrorKind kind = ErrorKind::io;
  std::string message;
  std::vector<std::uint8_t> bytes;  // the offending input, when there is some

  // "invalid_byte: ... [bytes: 0A FF]" for logs.
  std::string describe() const;
};

inline Error make_error(ErrorKind kind, std::string message, std::vector<std::uint8_t> bytes = {}) {
  return Error{kind, std::move(message), std::move(bytes)};
}

// Result<T>: either a T or an Error. Result<void> is written `Status`.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT implicit on purpose
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

struct Ok {};
using Status = Result<Ok>;
inline Status ok_status() { return Ok{}; }

// "61 31 C0 80", at most `limit` bytes then "..." (logs must stay readable).
std::string hex_bytes(const std::uint8_t* data, std::size_t size, std::size_t limit = 64);
inline std::string hex_bytes(const std::vector<std::uint8_t>& bytes, std::size_t limit = 64) {
  return hex_bytes(bytes.data(), bytes.size(), limit);
}

}  // namespace teamd::nxt
