// Where something came from in a source file: file (interned path), line and column, both
// 1-based. Carried by agent declarations, plans and body steps for error reports.
#pragma once

#include <teamd/atom.h>

#include <cstdint>
#include <string>

namespace teamd {

struct SourcePos {
  AtomId file = atoms::nil;  // atoms::nil when the text had no file (a message, a string)
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

// "file:line:column" (or "line:column" without a file).
std::string to_string(const SourcePos& pos);

}  // namespace teamd
