// Java's String.replaceAll(regex, replacement) on std::regex (ECMAScript syntax, close to
// java.util.regex for the patterns agents use). Used by .delete, .replace and .list_files.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace teamd::stdlib {

// Nothing when the pattern or the replacement is invalid (Java would throw).
std::optional<std::string> java_replace_all(std::string_view text, std::string_view regex,
                                            std::string_view replacement);
// Java's String.matches(regex): the whole text matches; nothing for an invalid pattern.
std::optional<bool> java_matches(std::string_view text, std::string_view regex);

}  // namespace teamd::stdlib
