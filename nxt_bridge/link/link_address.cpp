// Parsing robot link URLs.
#include "link/link_address.h"

#include <cstdio>

#include "protocol/text_fields.h"

namespace teamd::nxt {
namespace {

Error bad(std::string_view url, std::string why) {
  return make_error(ErrorKind::bad_address, "'" + std::string(url) + "': " + why);
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string LinkAddress::url() const {
  switch (scheme) {
    case Scheme::tcp:
      return "tcp://" + host + ":" + std::to_string(port);
    case Scheme::mem:
      return "mem://" + name;
    case Scheme::bt: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "bt://%02X:%02X:%02X:%02X:%02X:%02X/%u", bt[0], bt[1], bt[2],
                    bt[3], bt[4], bt[5], channel);
      return buf;
    }
  }
  return {};
}

Result<LinkAddress> parse_link_address(std::string_view url) {
  LinkAddress a;
  if (url.starts_with("tcp://")) {
    const auto rest = url.substr(6);
    const auto colon = rest.rfind(':');
    if (colon == std::string_view::npos || colon == 0) return bad(url, "expected tcp://HOST:PORT");
    auto port = parse_unsigned(rest.substr(colon + 1), 65535);
    if (!port) return bad(url, "bad port");
    a.scheme = LinkAddress::Scheme::tcp;
    a.host = std::string(rest.substr(0, colon));
    if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') {
      a.host = a.host.substr(1, a.host.size() - 2);  // [::1]
    }
    a.port = static_cast<std::uint16_t>(*port);
    return a;
  }
  if (url.starts_with("bt://")) {
    auto rest = url.substr(5);
    a.scheme = LinkAddress::Scheme::bt;
    if (const auto slash = rest.find('/'); slash != std::string_view::npos) {
      auto ch = parse_unsigned(rest.substr(slash + 1), 30);
      if (!ch || *ch == 0) return bad(url, "RFCOMM channel must be 1..30");
      a.channel = static_cast<std::uint8_t>(*ch);
      rest = rest.substr(0, slash);
    }
    if (rest.size() != 17) return bad(url, "expected bt://AA:BB:CC:DD:EE:FF[/CHANNEL]");
    for (int i = 0; i < 6; ++i) {
      const int hi = hex_digit(rest[i * 3]), lo = hex_digit(rest[i * 3 + 1]);
      if (hi < 0 || lo < 0 || (i < 5 && rest[i * 3 + 2] != ':')) {
        return bad(url, "expected bt://AA:BB:CC:DD:EE:FF[/CHANNEL]");
      }
      a.bt[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return a;
  }
  if (url.starts_with("mem://")) {
    a.scheme = LinkAddress::Scheme::mem;
    a.name = std::string(url.substr(6));
    if (a.name.empty()) return bad(url, "expected mem://NAME");
    return a;
  }
  return bad(url, "unknown scheme (use tcp://, bt:// or mem://)");
}

}  // namespace teamd::nxt
