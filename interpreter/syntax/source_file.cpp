// File reading with errno mapped to a message in one place.
#include "syntax/source_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace teamd::syntax {

bool read_source_file(const std::string& path, std::string& text, std::string& problem) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    problem = "it is a directory";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem = std::strerror(errno);
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0) {
    problem = "cannot determine its size";
    return false;
  }
  text.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(text.data(), size)) {
    problem = std::strerror(errno);
    return false;
  }
  // A UTF-8 byte-order mark (editors on Windows write one) is skipped: it said "found '?'".
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  return true;
}

std::string canonical_path(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  if (ec) p = std::filesystem::absolute(path, ec).lexically_normal();
  return p.string();
}

}  // namespace teamd::syntax
