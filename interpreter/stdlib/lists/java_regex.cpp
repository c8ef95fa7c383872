// Java replacement strings: "$n" is group n, "\x" is x literally; ECMAScript's format
// string uses "$n" and "$$", so the replacement is translated.
#include "stdlib/lists/java_regex.h"

#include <mutex>
#include <regex>

namespace teamd::stdlib {
namespace {

// libstdc++'s std::regex compiles and matches through the global locale's ctype<char>
// facet, which fills its narrow() cache lazily without synchronisation: two agents on two
// workers compiling a pattern at once race on it (TSan saw it in the token ring). Regex
// replacement is rare in agent programs, so one lock is cheaper than a locale per thread.
std::mutex& regex_mutex() {
  static std::mutex mutex;
  return mutex;
}

bool is_literal(std::string_view regex) {
  return !regex.empty() && regex.find_first_of("\\^$.|?*+()[]{}") == std::string_view::npos;
}

// Java's replaceAll for a pattern without metacharacters: every non-overlapping occurrence,
// left to right (the common `.delete("ring", S, R)`), without compiling a regex.
std::string replace_literal(std::string_view text, std::string_view literal,
                            std::string_view format) {
  std::string out;
  std::size_t last = 0;
  for (std::size_t at = text.find(literal); at != std::string_view::npos;
       at = text.find(literal, last)) {
    out.append(text, last, at - last).append(format);
    last = at + literal.size();
  }
  return out.append(text, last);
}

}  // namespace

std::optional<std::string> java_replace_all(std::string_view text, std::string_view regex,
                                            std::string_view replacement) {
  std::string format;
  for (std::size_t i = 0; i < replacement.size(); ++i) {
    const char c = replacement[i];
    if (c == '\\') {
      if (++i >= replacement.size()) return std::nullopt;  // "character to be escaped is missing"
      if (replacement[i] == '$')
        format += "$$";
      else
        format += replacement[i];
    } else if (c == '$') {
      if (i + 1 >= replacement.size() || replacement[i + 1] < '0' || replacement[i + 1] > '9')
        return std::nullopt;  // "Illegal group reference"
      format += '$';
    } else {
      format += c;
    }
  }
  if (is_literal(regex) && format.find('$') == std::string::npos)
    return replace_literal(text, regex, format);
  const std::lock_guard lock(regex_mutex());
  try {
    const std::regex re{std::string(regex)};
    return std::regex_replace(std::string(text), re, format);
  } catch (const std::regex_error&) {
    return std::nullopt;
  }
}

}  // namespace teamd::stdlib

namespace teamd::stdlib {

std::optional<bool> java_matches(std::string_view text, std::string_view regex) {
  const std::lock_guard lock(regex_mutex());
  try {
    const std::regex re{std::string(regex)};
    return std::regex_match(std::string(text), re);
  } catch (const std::regex_error&) {
    return std::nullopt;
  }
}

}  // namespace teamd::stdlib
