// Field helpers for the text profiles.
#include "protocol/text_fields.h"

#include <array>
#include <cmath>
#include <cstdio>

#include "protocol/messages.h"

namespace teamd::nxt {

std::optional<double> parse_decimal(std::string_view t) {
  std::size_t i = 0;
  bool negative = false;
  if (i < t.size() && t[i] == '-') {
    negative = true;
    ++i;
  }
  std::size_t int_digits = 0, frac_digits = 0;
  double value = 0;
  while (i < t.size() && t[i] >= '0' && t[i] <= '9') {
    value = value * 10 + (t[i] - '0');
    ++i;
    ++int_digits;
  }
  if (int_digits == 0 || int_digits > 7) return std::nullopt;
  if (i < t.size() && t[i] == '.') {
    ++i;
    double scale = 0.1;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') {
      value += (t[i] - '0') * scale;
      scale /= 10;
      ++i;
      ++frac_digits;
    }
    if (frac_digits == 0 || frac_digits > 6) return std::nullopt;
  }
  if (i != t.size()) return std::nullopt;
  return negative ? -value : value;
}

std::optional<std::uint64_t> parse_unsigned(std::string_view t, std::uint64_t max) {
  if (t.empty() || t.size() > 10) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : t) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  if (v > max) return std::nullopt;
  return v;
}

std::string format_decimal(double value) {
  const double tenths = std::round(value * 10.0);
  char buf[32];
  if (std::fmod(tenths, 10.0) == 0) {
    std::snprintf(buf, sizeof buf, "%.0f", tenths / 10.0);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f", tenths / 10.0);
  }
  std::string out = buf;
  if (out == "-0") out = "0";
  return out;
}

std::optional<std::vector<std::string_view>> split_tokens(std::string_view text,
                                                          std::size_t max_tokens) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    if (out.size() + 1 == max_tokens) {
      out.push_back(text.substr(start));
      break;
    }
    const std::size_t space = text.find(' ', start);
    out.push_back(text.substr(start, space == std::string_view::npos ? space : space - start));
    if (space == std::string_view::npos) break;
    start = space + 1;
  }
  for (auto t : out) {
    if (t.empty()) return std::nullopt;
  }
  return out;
}

Error malformed_message(std::string_view text, std::string why) {
  return make_error(ErrorKind::malformed_message, "'" + std::string(text) + "': " + why,
                    std::vector<std::uint8_t>(text.begin(), text.end()));
}

bool is_lejos_colour(std::string_view name) {
  static constexpr std::array<std::string_view, 13> names = {
      "Red",   "Green", "Blue", "Yellow",     "Navy",      "Orange", "White",
      "Black", "Pink",  "Gray", "Light gray", "Dark Gray", "Cyan"};
  for (auto n : names) {
    if (n == name) return true;
  }
  return false;
}

std::string_view command_kind_name(CommandKind kind) {
  switch (kind) {
    case CommandKind::go_to:
      return "goto";
    case CommandKind::stop:
      return "stop";
    case CommandKind::beep:
      return "beep";
    case CommandKind::attend:
      return "attend";
    case CommandKind::start_search:
      return "start_search";
    case CommandKind::stop_search:
      return "stop_search";
    case CommandKind::remove_sheet:
      return "remove_sheet";
  }
  return "unknown";
}

int colour_severity(std::string_view colour) {
  if (colour == "Red") return 3;
  if (colour == "Navy") return 2;
  if (colour == "Green") return 1;
  return 0;
}

}  // namespace teamd::nxt
