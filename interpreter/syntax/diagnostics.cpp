// Line tables and the three-line diagnostic format.
#include "syntax/diagnostics.h"

#include <algorithm>
#include <cstring>

namespace teamd {

std::string format_diagnostic(const Diagnostic& d) {
  std::string out = d.file;
  if (d.line > 0) {
    if (!out.empty()) out += ':';
    out += std::to_string(d.line) + ":" + std::to_string(d.column);
  }
  out += d.severity == Diagnostic::Severity::error ? ": error: " : ": warning: ";
  out += d.message;
  if (d.line == 0) return out;
  out += '\n';
  out += d.source_line;
  out += '\n';
  // The caret line keeps the line's tabs so that the caret lines up in a terminal.
  std::uint32_t column = 1;
  for (char c : d.source_line) {
    if (column >= d.column) break;
    if ((static_cast<unsigned char>(c) & 0xC0) == 0x80) continue;  // UTF-8 continuation
    out += c == '\t' ? '\t' : ' ';
    ++column;
  }
  while (column < d.column) {  // past the end of the line (an error at end of input)
    out += ' ';
    ++column;
  }
  out += '^';
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::error; });
}

std::string format_errors(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Diagnostic::Severity::error) continue;
    if (!out.empty()) out += '\n';
    out += format_diagnostic(d);
  }
  return out;
}

namespace syntax {

SourceText::SourceText(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {
  line_starts_.reserve(text.size() / 32 + 1);
  line_starts_.push_back(0);
  const char* const begin = text.data();
  const char* const end = begin + text.size();
  for (const char* p = begin; p != end;) {
    const auto* newline =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!newline) break;
    p = newline + 1;
    line_starts_.push_back(static_cast<std::uint32_t>(p - begin));
  }
}

std::uint32_t SourceText::line_of(std::uint32_t offset) const {
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  return static_cast<std::uint32_t>(it - line_starts_.begin());
}

std::uint32_t SourceText::line_of(std::uint32_t offset, std::uint32_t hint) const {
  const auto lines = static_cast<std::uint32_t>(line_starts_.size());
  if (hint >= 1 && hint <= lines && line_starts_[hint - 1] <= offset) {
    for (std::uint32_t line = hint; line < hint + 4; ++line)
      if (line == lines || offset < line_starts_[line]) return line;
  }
  return line_of(offset);
}

std::uint32_t SourceText::column_in_line(std::uint32_t line, std::uint32_t offset) const {
  const std::uint32_t start = line_starts_[line - 1];
  const std::uint32_t end = std::min(offset, static_cast<std::uint32_t>(text_.size()));
  if (end <= start) return 1;
  // Columns count code points: in ASCII text (checked eight bytes at a time) they are bytes.
  std::uint32_t i = start;
  std::uint64_t high = 0;
  for (; i + 8 <= end; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, text_.data() + i, 8);
    high |= word;
  }
  for (; i < end; ++i) high |= static_cast<unsigned char>(text_[i]);
  if ((high & 0x8080808080808080ull) == 0) return end - start + 1;
  std::uint32_t column = 1;
  for (i = start; i < end; ++i)
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
  return column;
}

std::string_view SourceText::line_text(std::uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  const std::uint32_t start = line_starts_[line - 1];
  std::uint32_t end = line < line_starts_.size() ? line_starts_[line] - 1
                                                 : static_cast<std::uint32_t>(text_.size());
  if (end > start && text_[end - 1] == '\r') --end;
  return text_.substr(start, end - start);
}

Diagnostic SourceText::make(Diagnostic::Severity severity, std::uint32_t offset,
                            std::string message) const {
  Diagnostic d;
  d.severity = severity;
  d.file = file_;
  d.line = line_of(offset);
  d.column = column_of(offset);
  d.message = std::move(message);
  d.source_line = std::string(line_text(d.line));
  return d;
}

Diagnostic file_error(const std::string& file, std::string message) {
  Diagnostic d;
  d.file = file;
  d.message = std::move(message);
  return d;
}

}  // namespace syntax
}  // namespace teamd
