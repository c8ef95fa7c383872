// PACKET framing: chunking on the way out, a resumable header/payload state machine on the
// way in.
#include "wire/packet.h"

#include <algorithm>
#include <string>

namespace teamd::nxt {

Status append_packets(std::span<const std::uint8_t> stream, std::size_t max_payload,
                      std::vector<std::uint8_t>& out) {
  if (max_payload == 0 || max_payload > pc_max_payload) {
    return make_error(ErrorKind::unsupported,
                      "packet payload limit must be 1..65535, not " + std::to_string(max_payload));
  }
  out.reserve(out.size() + stream.size() + 2 * (stream.size() / max_payload + 1));
  for (std::size_t at = 0; at < stream.size();) {
    const std::size_t n = std::min(max_payload, stream.size() - at);
    out.push_back(static_cast<std::uint8_t>(n & 0xFF));
    out.push_back(static_cast<std::uint8_t>(n >> 8));
    out.insert(out.end(), stream.begin() + static_cast<std::ptrdiff_t>(at),
               stream.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  }
  return ok_status();
}

Status PacketDecoder::feed(std::span<const std::uint8_t> in, std::vector<std::uint8_t>& stream) {
  if (failed_) return *failed_;
  std::size_t i = 0;
  while (i < in.size()) {
    if (end_of_stream_) {
      ignored_after_end_ += in.size() - i;
      return ok_status();
    }
    if (remaining_ > 0) {
      const std::size_t n = std::min(remaining_, in.size() - i);
      stream.insert(stream.end(), in.begin() + static_cast<std::ptrdiff_t>(i),
                    in.begin() + static_cast<std::ptrdiff_t>(i + n));
      remaining_ -= n;
      i += n;
      continue;
    }
    header_[header_have_++] = in[i++];
    if (header_have_ < 2) continue;
    header_have_ = 0;
    const std::size_t length = header_[0] | (std::size_t{header_[1]} << 8);
    if (length == 0) {
      end_of_stream_ = true;
      continue;
    }
    if (length > max_payload_) {
      // Keep what followed the header too: it helps a person see what the peer sent.
      std::vector<std::uint8_t> bytes{header_[0], header_[1]};
      bytes.insert(bytes.end(), in.begin() + static_cast<std::ptrdiff_t>(i),
                   in.begin() + static_cast<std::ptrdiff_t>(std::min(in.size(), i + 30)));
      failed_ = make_error(ErrorKind::oversize_packet,
                           "packet of " + std::to_string(length) + " bytes (limit " +
                               std::to_string(max_payload_) + ")",
                           std::move(bytes));
      return *failed_;
    }
    remaining_ = length;
  }
  return ok_status();
}

}  // namespace teamd::nxt
