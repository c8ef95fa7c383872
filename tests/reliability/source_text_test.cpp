// Issue 14, defect 10: invalid UTF-8 inside a string literal or a quoted atom is an error at
// its file:line:column (docs/language.md), as outside them; it was accepted and printed raw.
// A UTF-8 byte-order mark at the start of a file is skipped (it gave "found '?'").
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mas_fixture.h"
#include "syntax/parse.h"

namespace teamd::reliability {
namespace {

std::string errors_of(const std::string& text) {
  auto parsed = parse_agent_text(text, "u.asl");
  std::string out;
  for (const Diagnostic& d : parsed.diagnostics) out += format_diagnostic(d) + "\n";
  return parsed.ok() ? "" : out;
}

TEST(SourceText, invalid_utf8_in_a_string_literal_is_an_error_with_its_position) {
  for (const std::string bad : {"\xFF\xFE", "\xC0\xAF", "\xED\xA0\x80", "\xE2\x82"}) {
    const std::string errors = errors_of("!g.\n+!g <- .print(\"ab" + bad + "\").\n");
    EXPECT_NE(errors.find("u.asl:2:18: error: invalid UTF-8 byte sequence in a string"),
              std::string::npos)
        << errors;
  }
  const std::string atom = errors_of("!g.\n+!g <- X = 'a\xC0\xAF'.\n");
  EXPECT_NE(atom.find("u.asl:2:14: error: invalid UTF-8 byte sequence in a quoted atom"),
            std::string::npos)
      << atom;
}

TEST(SourceText, valid_utf8_in_strings_is_kept) {
  EXPECT_EQ(errors_of("!g.\n+!g <- .print(\"caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\").\n"), "");
}

TEST(SourceText, a_byte_order_mark_is_skipped) {
  ProjectDir dir("bom");
  const std::string path = dir.write("bom.asl", "\xEF\xBB\xBF!g.\n+!g <- .print(hello).\n");
  auto parsed = parse_agent_file(path);
  std::string errors;
  for (const Diagnostic& d : parsed.diagnostics) errors += format_diagnostic(d) + "\n";
  EXPECT_TRUE(parsed.ok()) << errors;
  ASSERT_TRUE(parsed.value);
  EXPECT_EQ(parsed.value->goals.size(), 1u);
}

}  // namespace
}  // namespace teamd::reliability
