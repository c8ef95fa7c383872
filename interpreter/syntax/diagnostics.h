// Diagnostics for source files: `file:line:column: error|warning: message`, then the
// source line and a caret under the column, like Lua's single error path. Plain data.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace teamd {

struct Diagnostic {
  enum class Severity { error, warning };
  Severity severity = Severity::error;
  std::string file;          // empty for text without a file (a message, a string)
  std::uint32_t line = 0;    // 1-based; 0 when the problem concerns the whole file
  std::uint32_t column = 0;  // 1-based, in characters (UTF-8 code points)
  std::string message;
  std::string source_line;  // the text of the line, without its newline
};

// The three-line form (one line when there is no position), without a final newline.
std::string format_diagnostic(const Diagnostic& diagnostic);

bool has_errors(const std::vector<Diagnostic>& diagnostics);

// The errors (not the warnings), each in format_diagnostic's form, one after the other.
std::string format_errors(const std::vector<Diagnostic>& diagnostics);

namespace syntax {

// A text with its line starts, turning byte offsets into lines and columns.
class SourceText {
 public:
  SourceText(std::string_view text, std::string file);

  const std::string& file() const { return file_; }
  std::string_view text() const { return text_; }
  std::uint32_t line_of(std::uint32_t offset) const;
  // The same, looking first at line `hint` and the few after it (offsets asked for in
  // source order are found without a search).
  std::uint32_t line_of(std::uint32_t offset, std::uint32_t hint) const;
  std::uint32_t column_of(std::uint32_t offset) const {
    return column_in_line(line_of(offset), offset);
  }
  std::uint32_t column_in_line(std::uint32_t line, std::uint32_t offset) const;
  std::string_view line_text(std::uint32_t line) const;

  Diagnostic make(Diagnostic::Severity severity, std::uint32_t offset, std::string message) const;
  Diagnostic error(std::uint32_t offset, std::string message) const {
    return make(Diagnostic::Severity::error, offset, std::move(message));
  }
  Diagnostic warning(std::uint32_t offset, std::string message) const {
    return make(Diagnostic::Severity::warning, offset, std::move(message));
  }

 private:
  std::string_view text_;
  std::string file_;
  std::vector<std::uint32_t> line_starts_;
};

// An error about a whole file (cannot open it, ...): no line, no caret.
Diagnostic file_error(const std::string& file, std::string message);

}  // namespace syntax
}  // namespace teamd
