// The wire form of a host's directory facilitator registrations (retained on
// teamd/MAS/df/HOST): the host's incarnation, then (agent, service) pairs, length-prefixed
// so that a service may hold any bytes.
#pragma once

#include <teamd/transport.h>

#include <optional>
#include <string>
#include <string_view>

namespace teamd::transport {

struct DirectoryMessage {
  std::string incarnation;
  DirectoryEntries entries;
};
std::string encode_directory(const DirectoryMessage& message);
std::optional<DirectoryMessage> decode_directory(std::string_view bytes);

}  // namespace teamd::transport
