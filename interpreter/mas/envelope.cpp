// The wire form of an Envelope (<teamd/transport.h>): a version byte, then each field as its
// decimal length, ':' and its bytes, in a fixed order. Any byte may occur in a field.
#include <teamd/transport.h>

#include <charconv>

namespace teamd {
namespace {

constexpr char kEnvelopeVersion = '1';

void put_field(std::string& out, std::string_view field) {
  out += std::to_string(field.size());
  out += ':';
  out += field;
}

bool take_field(std::string_view& in, std::string& field) {
  const auto colon = in.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon > 10) return false;
  std::size_t length = 0;
  auto [ptr, ec] = std::from_chars(in.data(), in.data() + colon, length);
  if (ec != std::errc() || ptr != in.data() + colon || length > in.size() - colon - 1) return false;
  field.assign(in.substr(colon + 1, length));
  in.remove_prefix(colon + 1 + length);
  return true;
}

template <typename Number>
bool take_number(std::string_view& in, Number& value) {
  std::string text;
  if (!take_field(in, text)) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

std::string encode(const Envelope& e) {
  std::string out(1, kEnvelopeVersion);
  out.reserve(64 + e.content.size());
  put_field(out, std::to_string(static_cast<int>(e.kind)));
  for (const std::string* f : {&e.from_host, &e.to_host, &e.sender, &e.receiver, &e.performative,
                               &e.content, &e.message_id, &e.in_reply_to})
    put_field(out, *f);
  put_field(out, std::to_string(e.status));
  put_field(out, std::to_string(static_cast<long long>(e.deadline_ms)));
  return out;
}

std::optional<Envelope> decode(std::string_view in) {
  if (in.empty() || in.front() != kEnvelopeVersion) return std::nullopt;
  in.remove_prefix(1);
  Envelope e;
  int kind = 0;
  long long deadline = 0;
  if (!take_number(in, kind) || kind < 0 || kind > static_cast<int>(Envelope::Kind::stop_mas))
    return std::nullopt;
  e.kind = static_cast<Envelope::Kind>(kind);
  for (std::string* f : {&e.from_host, &e.to_host, &e.sender, &e.receiver, &e.performative,
                         &e.content, &e.message_id, &e.in_reply_to})
    if (!take_field(in, *f)) return std::nullopt;
  if (!take_number(in, e.status) || !take_number(in, deadline) || !in.empty()) return std::nullopt;
  e.deadline_ms = static_cast<double>(deadline);
  return e;
}

}  // namespace teamd
