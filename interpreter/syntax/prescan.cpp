// The pre-scan: one loop over the bytes, tracking strings, comments and bracket depth.
#include "syntax/prescan.h"

#include <array>

namespace teamd::syntax {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 when it is invalid.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  std::uint32_t min = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    min = 0x80;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    min = 0x800;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  std::uint32_t code = c & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

// Bytes the scan just steps over: everything but NUL, non-ASCII, '/', quotes and brackets.
constexpr std::array<bool, 256> plain_bytes = [] {
  std::array<bool, 256> plain{};
  for (int c = 1; c < 0x80; ++c) plain[static_cast<std::size_t>(c)] = true;
  for (const char c : {'/', '"', '\'', '(', '[', '{', ')', ']', '}'})
    plain[static_cast<unsigned char>(c)] = false;
  return plain;
}();

ScanProblem problem(std::size_t offset, std::string message) {
  return ScanProblem{static_cast<std::uint32_t>(offset), std::move(message)};
}

}  // namespace

ScanResult prescan(std::string_view text, std::size_t max_nesting) {
  ScanResult result;
  std::size_t depth = 0;
  const std::size_t size = text.size();
  std::size_t i = 0;
  while (i < size) {
    while (i < size && plain_bytes[static_cast<unsigned char>(text[i])]) ++i;
    if (i == size) break;
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0) {
      result.problem = problem(i, "the file is binary (it contains a NUL byte), not source text");
      return result;
    }
    if (c >= 0x80) {
      const std::size_t n = utf8_length(text, i);
      if (n == 0) {
        result.problem = problem(i, "invalid UTF-8 byte sequence (is this a binary file?)");
        return result;
      }
      i += n;
      continue;
    }
    if (c == '/' && i + 1 < size && text[i + 1] == '/') {
      while (i < size && text[i] != '\n' && text[i] != '\0') ++i;
      continue;
    }
    if (c == '/' && i + 1 < size && text[i + 1] == '*') {
      const std::size_t close = text.find("*/", i + 2);
      if (close == std::string_view::npos) {
        result.problem = problem(i, "unterminated comment: '/*' without '*/'");
        return result;
      }
      if (text.substr(i, close - i).find('\0') != std::string_view::npos) {
        result.problem = problem(i, "the file is binary (it contains a NUL byte), not source text");
        return result;
      }
      i = close + 2;
      continue;
    }
    if (c == '"' || c == '\'') {
      // Strings end at the line's end; quoted atoms may span lines (as in Jason).
      const std::size_t start = i++;
      while (i < size && text[i] != static_cast<char>(c)) {
        if (text[i] == '\0') break;
        if (c == '"' && (text[i] == '\n' || text[i] == '\r')) break;
        if (c == '"' && text[i] == '\\' && i + 1 < size) ++i;
        if (static_cast<unsigned char>(text[i]) >= 0x80) {
          // Inside quotes too (FF FE, the overlong C0 AF, the surrogate ED A0 80 were taken).
          const std::size_t n = utf8_length(text, i);
          if (n == 0) {
            result.problem = problem(i, std::string("invalid UTF-8 byte sequence in a ") +
                                            (c == '"' ? "string" : "quoted atom"));
            return result;
          }
          i += n;
          continue;
        }
        ++i;
      }
      if (i >= size || text[i] != static_cast<char>(c)) {
        result.problem =
            problem(start, c == '"' ? "unterminated string" : "unterminated quoted atom");
        return result;
      }
      ++i;
      continue;
    }
    if (c == '(' || c == '[' || c == '{') {
      if (++depth > result.max_depth) result.max_depth = depth;
      if (depth > max_nesting) {
        result.problem =
            problem(i, "brackets nested more than " + std::to_string(max_nesting) + " levels deep");
        return result;
      }
    } else if ((c == ')' || c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    ++i;
  }
  return result;
}

}  // namespace teamd::syntax
