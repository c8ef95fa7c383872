// Robot link URLs: tcp://HOST:PORT (fake NXT, serial-to-TCP bridges), bt://AA:BB:CC:DD:EE:FF[/CH]
// (BlueZ RFCOMM, channel 1 by default), mem://NAME (an in-process fake NXT). Pure values.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "wire/result.h"

namespace teamd::nxt {

struct LinkAddress {
  enum class Scheme : std::uint8_t { tcp, bt, mem };
  Scheme scheme = Scheme::tcp;
  std::string host;                  // tcp
  std::uint16_t port = 0;            // tcp (0 only for listening: pick one)
  std::array<std::uint8_t, 6> bt{};  // bt, in printed order (00:16:53:... -> bt[0] = 0x00)
  std::uint8_t channel = 1;          // bt: RFCOMM channel 1..30
  std::string name;                  // mem

  std::string url() const;
};

Result<LinkAddress> parse_link_address(std::string_view url);

}  // namespace teamd::nxt
