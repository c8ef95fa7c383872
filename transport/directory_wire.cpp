// encode_directory / decode_directory (transport/directory_wire.h).
#include "directory_wire.h"

#include <charconv>

namespace teamd::transport {
namespace {

void put_directory_field(std::string& out, std::string_view field) {
  out += std::to_string(field.size());
  out += ':';
  out += field;
}

bool take_directory_field(std::string_view& in, std::string& field) {
  const auto colon = in.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon > 10) return false;
  std::size_t length = 0;
  auto [ptr, ec] = std::from_chars(in.data(), in.data() + colon, length);
  if (ec != std::errc() || ptr != in.data() + colon || length > in.size() - colon - 1) return false;
  field = std::string(in.substr(colon + 1, length));
  in.remove_prefix(colon + 1 + length);
  return true;
}

}  // namespace

std::string encode_directory(const DirectoryMessage& message) {
  std::string out = "D";
  put_directory_field(out, message.incarnation);
  for (const auto& [agent, service] : message.entries) {
    put_directory_field(out, agent);
    put_directory_field(out, service);
  }
  return out;
}

std::optional<DirectoryMessage> decode_directory(std::string_view in) {
  if (in.empty() || in.front() != 'D') return std::nullopt;
  in.remove_prefix(1);
  DirectoryMessage m;
  if (!take_directory_field(in, m.incarnation)) return std::nullopt;
  while (!in.empty()) {
    std::pair<std::string, std::string> entry;
    if (!take_directory_field(in, entry.first) || !take_directory_field(in, entry.second))
      return std::nullopt;
    m.entries.push_back(std::move(entry));
  }
  return m;
}

}  // namespace teamd::transport
