// LeJOS PACKET framing: each packet is a 2-byte little-endian payload length and the payload;
// payloads join into one byte stream; a zero-length packet (00 00) ends the stream for good.
// Encoder and decoder are plain values; one decoder per connection, not thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "wire/result.h"

namespace teamd::nxt {

// A LeJOS robot flushes through a 254-byte buffer; the PC side may send up to 65535.
inline constexpr std::size_t robot_max_payload = 254;
inline constexpr std::size_t pc_max_payload = 65535;

// Appends one flush of `stream` as packets of at most `max_payload` (1..65535) bytes each.
// An empty flush sends nothing: an empty packet would mean end of stream.
Status append_packets(std::span<const std::uint8_t> stream, std::size_t max_payload,
                      std::vector<std::uint8_t>& out);

// The packet that closes a stream (send only to close).
inline std::vector<std::uint8_t> end_of_stream_packet() { return {0x00, 0x00}; }

class PacketDecoder {
 public:
  // Packets announcing more than `max_payload` bytes are rejected (LeJOS robots send <= 254).
  explicit PacketDecoder(std::size_t max_payload = pc_max_payload) : max_payload_(max_payload) {}

  // Appends the payload bytes of `link_bytes` to `stream`. Handles headers and payloads split
  // across reads and several packets in one read. After 00 00 further bytes are ignored
  // (end of stream is sticky). An oversize header is an error, and errors are sticky.
  Status feed(std::span<const std::uint8_t> link_bytes, std::vector<std::uint8_t>& stream);

  bool end_of_stream() const { return end_of_stream_; }
  // True while a header or payload is incomplete (a close now truncates a packet).
  bool mid_packet() const { return header_have_ != 0 || remaining_ != 0; }
  std::size_t ignored_after_end() const { return ignored_after_end_; }

 private:
  std::size_t max_payload_;
  std::uint8_t header_[2] = {0, 0};
  int header_have_ = 0;
  std::size_t remaining_ = 0;
  bool end_of_stream_ = false;
  std::size_t ignored_after_end_ = 0;
  std::optional<Error> failed_;
};

}  // namespace teamd::nxt
