// Reading source files whole, and the canonical form of a path (for include cycles).
// Plain functions; OS errors become a message here and nowhere else.
#pragma once

#include <string>

namespace teamd::syntax {

// Reads the file into `text`; on failure returns false with `problem` set.
bool read_source_file(const std::string& path, std::string& text, std::string& problem);

// The absolute, normalised path (symlinks resolved where they exist).
std::string canonical_path(const std::string& path);

}  // namespace teamd::syntax
