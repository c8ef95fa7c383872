// Java's modified UTF-8 as DataOutputStream.writeUTF / DataInputStream.readUTF use it:
// 2-byte big-endian length, U+0000 as C0 80, supplementary characters as surrogate pairs.
// Encoding is byte-identical to the JDK; decoding is stricter than the JDK (it rejects
// overlong forms, raw 00 bytes and unpaired surrogates). Pure functions, thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "wire/result.h"

namespace teamd::nxt {

inline constexpr std::size_t max_utf_bytes = 65535;

// Appends writeUTF(text) (length + body) to `out`. UTF-16 in: the JDK's exact behaviour,
// lone surrogates included. On error `out` is unchanged.
Status write_utf16(std::u16string_view text, std::vector<std::uint8_t>& out);

// The same for UTF-8 text (teamd's strings); the text must be valid UTF-8.
Status write_utf(std::string_view utf8, std::vector<std::uint8_t>& out);

// Bytes writeUTF would produce for the body alone (no length); error when > 65535.
Result<std::size_t> mutf8_length(std::string_view utf8);

// Decodes a modified UTF-8 body (no length prefix), strictly.
Result<std::u16string> decode_mutf8_utf16(std::span<const std::uint8_t> body);
Result<std::string> decode_mutf8(std::span<const std::uint8_t> body);

// One readUTF from the front of a byte stream.
struct ReadUtf {
  std::string text;      // UTF-8
  std::size_t consumed;  // length prefix + body
};
// nullopt: the stream does not yet hold a whole string (wait for more bytes).
Result<std::optional<ReadUtf>> read_utf(std::span<const std::uint8_t> stream);

// UTF-16 <-> UTF-8 helpers (strict: unpaired surrogates and invalid UTF-8 are errors).
Result<std::u16string> utf8_to_utf16(std::string_view utf8);
Result<std::string> utf16_to_utf8(std::u16string_view utf16);

}  // namespace teamd::nxt
