// The fuzz entry points, one per target, shared by the libFuzzer binaries (fuzz/) and the
// regression tests (tests/reliability/), which feed every saved input to the same function.
// Each entry returns normally on any input; a broken invariant aborts (a crash to report).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace teamd::fuzz {

using Entry = void (*)(const std::uint8_t* data, std::size_t size);

struct Target {
  std::string_view name;  // fuzz_<name> binary, fuzz/corpus/<name>/, fuzz/regressions/<name>/
  Entry entry;
};

void asl(const std::uint8_t* data, std::size_t size);             // parse_agent_text
void mas2j(const std::uint8_t* data, std::size_t size);           // parse_mas2j_text
void packet(const std::uint8_t* data, std::size_t size);          // PacketDecoder, MessageDecoder
void mutf8(const std::uint8_t* data, std::size_t size);           // modified UTF-8 decoding
void teamd_profile(const std::uint8_t* data, std::size_t size);   // parse_pc/robot_message
void legacy_profile(const std::uint8_t* data, std::size_t size);  // parse_legacy_*
void message(const std::uint8_t* data, std::size_t size);         // message contents, tellHow

const std::vector<Target>& targets();

}  // namespace teamd::fuzz
