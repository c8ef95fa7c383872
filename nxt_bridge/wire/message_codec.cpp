// Messages <-> PACKET(writeUTF) bytes.
#include "wire/message_codec.h"

#include "wire/mutf8.h"

namespace teamd::nxt {

Status encode_message(std::string_view message, std::size_t max_payload,
                      std::vector<std::uint8_t>& out) {
  // Small messages (all of teamd's) are built on the stack to keep the hot path allocation-free
  // apart from `out` itself.
  std::vector<std::uint8_t> utf;
  utf.reserve(message.size() + 2);
  if (auto st = write_utf(message, utf); !st) return st;
  return append_packets(utf, max_payload, out);
}

Status MessageDecoder::feed(std::span<const std::uint8_t> link_bytes,
                            std::vector<std::string>& messages) {
  if (failed_) return *failed_;
  if (auto st = packets_.feed(link_bytes, stream_); !st) {
    failed_ = st.error();
    return st;
  }
  for (;;) {
    auto read = read_utf(std::span(stream_).subspan(start_));
    if (!read) {
      Error e = read.error();
      // Show the whole string that failed, length prefix included.
      const std::size_t len =
          stream_.size() - start_ >= 2 ? ((stream_[start_] << 8) | stream_[start_ + 1]) + 2 : 0;
      const auto first = stream_.begin() + static_cast<std::ptrdiff_t>(start_);
      e.bytes.assign(first, first + static_cast<std::ptrdiff_t>(
                                        std::min<std::size_t>(len, stream_.size() - start_)));
      failed_ = e;
      return e;
    }
    if (!read->has_value()) break;
    messages.push_back(std::move((*read)->text));
    start_ += (*read)->consumed;
  }
  if (start_ == stream_.size()) {
    stream_.clear();
    start_ = 0;
  } else if (start_ > 4096) {
    stream_.erase(stream_.begin(), stream_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  return ok_status();
}

std::vector<std::uint8_t> MessageDecoder::pending() const {
  return std::vector<std::uint8_t>(stream_.begin() + static_cast<std::ptrdiff_t>(start_),
                                   stream_.end());
}

}  // namespace teamd::nxt
