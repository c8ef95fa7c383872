// Names and printing for bridge errors.
#include "wire/result.h"

namespace teamd::nxt {

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::truncated:
      return "truncated";
    case ErrorKind::overlong:
      return "overlong";
    case ErrorKind::invalid_byte:
      return "invalid_byte";
    case ErrorKind::lone_continuation:
      return "lone_continuation";
    case ErrorKind::too_long:
      return "too_long";
    case ErrorKind::invalid_text:
      return "invalid_text";
    case ErrorKind::oversize_packet:
      return "oversize_packet";
    case ErrorKind::end_of_stream:
      return "end_of_stream";
    case ErrorKind::malformed_message:
      return "malformed_message";
    case ErrorKind::unknown_message:
      return "unknown_message";
    case ErrorKind::unsupported:
      return "unsupported";
    case ErrorKind::bad_address:
      return "bad_address";
    case ErrorKind::connect_failed:
      return "connect_failed";
    case ErrorKind::timeout:
      return "timeout";
    case ErrorKind::io:
      return "io";
    case ErrorKind::closed:
      return "closed";
    case ErrorKind::write_backlog:
      return "write_backlog";
  }
  return "unknown";
}

std::string Error::describe() const {
  std::string out = error_kind_name(kind);
  if (!message.empty()) out += ": " + message;
  if (!bytes.empty()) out += " [bytes: " + hex_bytes(bytes) + "]";
  return out;
}

std::string hex_bytes(const std::uint8_t* data, std::size_t size, std::size_t limit) {
  static constexpr char digits[] = "0123456789ABCDEF";
  std::string out;
  const std::size_t shown = size < limit ? size : limit;
  out.reserve(shown * 3 + 8);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i) out += ' ';
    out += digits[data[i] >> 4];
    out += digits[data[i] & 0xF];
  }
  if (shown < size) out += " ... (" + std::to_string(size) + " bytes)";
  return out;
}

}  // namespace teamd::nxt
