// A fast pass over source text before X3 runs: rejects binary input (NUL bytes, invalid
// UTF-8), unterminated strings and comments, and bracket nesting deeper than the limit,
// so that the recursive-descent grammar never recurses deeper than the limit allows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace teamd::syntax {

struct ScanProblem {
  std::uint32_t offset = 0;
  std::string message;
};

struct ScanResult {
  std::optional<ScanProblem> problem;
  std::size_t max_depth = 0;  // deepest bracket nesting seen
};

// Brackets ( [ { are counted outside strings, quoted atoms and comments.
ScanResult prescan(std::string_view text, std::size_t max_nesting);

}  // namespace teamd::syntax
