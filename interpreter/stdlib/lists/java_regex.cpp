// Java replacement strings: "$n" is group n, "\x" is x literally; ECMAScript's format
// string uses "$n" and "$$", so the replacement is translated.
#include "stdlib/lists/java_regex.h"

#include <regex>

namespace teamd::stdlib {

std::optional<std::string> java_replace_all(std::string_view text, std::string_view regex,
                                            std::string_view replacement) {
  std::string format;
  for (std::size_t i = 0; i < replacement.size(); ++i) {
    const char c = replacement[i];
    if (c == '\\') {
      if (++i >= replacement.size()) return std::nullopt;  // "character to be escaped is missing"
      if (replacement[i] == '$') format += "$$";
      else format += replacement[i];
    } else if (c == '$') {
      if (i + 1 >= replacement.size() || replacement[i + 1] < '0' || replacement[i + 1] > '9')
        return std::nullopt;  // "Illegal group reference"
      format += '$';
    } else {
      format += c;
    }
  }
  try {
    const std::regex re{std::string(regex)};
    return std::regex_replace(std::string(text), re, format);
  } catch (const std::regex_error&) {
    return std::nullopt;
  }
}

}  // namespace teamd::stdlib
