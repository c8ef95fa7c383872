// Outbox and Inbox (transport/reliable_streams.h).
#include "reliable_streams.h"

#include <charconv>

namespace teamd::transport {
namespace {

void put_stream_field(std::string& out, std::string_view field) {
  out += std::to_string(field.size());
  out += ':';
  out += field;
}

bool take_stream_field(std::string_view& in, std::string_view& field) {
  const auto colon = in.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon > 10) return false;
  std::size_t length = 0;
  auto [ptr, ec] = std::from_chars(in.data(), in.data() + colon, length);
  if (ec != std::errc() || ptr != in.data() + colon || length > in.size() - colon - 1) return false;
  field = in.substr(colon + 1, length);
  in.remove_prefix(colon + 1 + length);
  return true;
}

}  // namespace

bool older_incarnation(std::string_view a, std::string_view b) {
  return a.size() != b.size() ? a.size() < b.size() : a < b;
}

std::string encode_sequenced(const Sequenced& s) {
  std::string out = "S";
  out.reserve(48 + s.body.size());
  put_stream_field(out, s.from_host);
  put_stream_field(out, s.from_incarnation);
  put_stream_field(out, s.to_incarnation);
  put_stream_field(out, std::to_string(s.seq));
  out += s.body;  // the rest
  return out;
}

std::optional<Sequenced> decode_sequenced(std::string_view in) {
  if (in.empty() || in.front() != 'S') return std::nullopt;
  in.remove_prefix(1);
  Sequenced s;
  std::string_view from, from_inc, to_inc, seq;
  if (!take_stream_field(in, from) || !take_stream_field(in, from_inc) ||
      !take_stream_field(in, to_inc) || !take_stream_field(in, seq))
    return std::nullopt;
  auto [ptr, ec] = std::from_chars(seq.data(), seq.data() + seq.size(), s.seq);
  if (ec != std::errc() || ptr != seq.data() + seq.size() || s.seq == 0) return std::nullopt;
  s.from_host = from;
  s.from_incarnation = from_inc;
  s.to_incarnation = to_inc;
  s.body = in;
  return s;
}

void Outbox::peer(const std::string& incarnation) {
  if (incarnation == peer_) return;
  peer_ = incarnation;
  next_ = 1;
  pending_.clear();
}

std::string Outbox::add(const std::string& from_host, const std::string& from_incarnation,
                        std::string topic, std::string body, SteadyTime now) {
  Sequenced s{from_host, from_incarnation, peer_, next_, std::move(body)};
  std::string payload = encode_sequenced(s);
  pending_.emplace(next_++, Pending{std::move(topic), payload, now});
  return payload;
}

void Outbox::acknowledged(const std::string& peer_incarnation, std::uint64_t up_to) {
  if (peer_incarnation != peer_) return;
  pending_.erase(pending_.begin(), pending_.upper_bound(up_to));
}

std::vector<const Outbox::Pending*> Outbox::due(SteadyTime older_than, SteadyTime now) {
  std::vector<const Pending*> out;
  for (auto& [seq, p] : pending_) {
    if (p.sent > older_than) continue;
    p.sent = now;
    out.push_back(&p);
  }
  return out;
}

std::vector<std::string> Inbox::accept(const Sequenced& s) {
  if (!incarnation_.empty() && older_incarnation(s.from_incarnation, incarnation_)) {
    ++repeats_;  // from a process of the sender's that ended before this one
    return {};
  }
  if (s.from_incarnation != incarnation_) {  // the sender restarted: a new stream
    incarnation_ = s.from_incarnation;
    next_ = 1;
    early_.clear();
  }
  std::vector<std::string> out;
  if (s.seq < next_ || early_.count(s.seq)) {
    ++repeats_;
    return out;
  }
  if (s.seq > next_) {
    early_.emplace(s.seq, s.body);
    return out;
  }
  out.push_back(s.body);
  ++next_;
  for (auto it = early_.begin(); it != early_.end() && it->first == next_; it = early_.erase(it)) {
    out.push_back(std::move(it->second));
    ++next_;
  }
  return out;
}

}  // namespace teamd::transport
