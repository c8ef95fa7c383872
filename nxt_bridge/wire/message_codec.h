// Text messages over a LeJOS link: each message is one writeUTF string, flushed, so it
// travels as PACKET(s) of writeUTF bytes. The decoder joins packets and cuts the stream into
// strings. One decoder per connection; not thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "wire/packet.h"
#include "wire/result.h"

namespace teamd::nxt {

// writeUTF(message); flush() with the given chunk size, appended to `out`.
Status encode_message(std::string_view message, std::size_t max_payload,
                      std::vector<std::uint8_t>& out);

class MessageDecoder {
 public:
  explicit MessageDecoder(std::size_t max_payload = pc_max_payload) : packets_(max_payload) {}

  // Feeds link bytes; appends every complete message to `messages`. An error (oversize packet,
  // malformed modified UTF-8) carries the offending bytes and is sticky.
  Status feed(std::span<const std::uint8_t> link_bytes, std::vector<std::string>& messages);

  bool end_of_stream() const { return packets_.end_of_stream(); }
  // Bytes of a message (or packet) not yet complete: what a close now cuts off.
  std::vector<std::uint8_t> pending() const;
  bool has_pending() const { return packets_.mid_packet() || start_ < stream_.size(); }

 private:
  PacketDecoder packets_;
  std::vector<std::uint8_t> stream_;
  std::size_t start_ = 0;  // first unread byte of stream_
  std::optional<Error> failed_;
};

}  // namespace teamd::nxt
