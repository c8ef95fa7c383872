// Java's Formatter for the conversions Jason programs use. %f rounds HALF_UP on the
// shortest decimal representation, as Java does (%.1f of 0.25 is 0.3).
#include "stdlib/output/java_format.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

struct Spec {
  int index = -1;         // explicit argument index (1-based), -1 for the next one
  bool relative = false;  // '<': the previous argument
  std::string flags;
  int width = -1;
  int precision = -1;
  char conversion = 0;
  bool has(char f) const { return flags.find(f) != std::string::npos; }
};

bool is_integral_long(double v) { return std::fabs(v) < 9.2e18 && v == std::trunc(v); }

// Text of a term converted by ASSyntax.termToObject (inside lists: numbers as int or double).
std::string object_text(const Term& t, bool top) {
  if (t.is_number()) {
    const double v = t.number_value();
    if (!top && is_integral_long(v)) return format_number(v);
    return java_double_text(v);
  }
  if (t.is_string()) return std::string(t.string_value());
  if (t.is_list()) {
    std::string out = "[";
    bool first = true;
    for (const Term* c = &t; c->is_cons(); c = &c->tail()) {
      if (!first) out += ", ";
      first = false;
      out += object_text(c->head(), false);
    }
    return out + "]";
  }
  return to_string(t);
}

bool is_boolean(const Term& t, bool* value) {
  if (!t.is_atom()) return false;
  if (t.atom_id() == atoms::true_)
    *value = true;
  else if (t.atom_id() == atoms::false_)
    *value = false;
  else
    return false;
  return true;
}

std::string pad(std::string text, const Spec& spec) {
  if (spec.width < 0 || static_cast<int>(text.size()) >= spec.width) return text;
  const std::size_t fill = static_cast<std::size_t>(spec.width) - text.size();
  if (spec.has('-')) return text + std::string(fill, ' ');
  if (spec.has('0')) {
    std::size_t sign =
        (!text.empty() && (text[0] == '-' || text[0] == '+' || text[0] == ' ')) ? 1 : 0;
    return text.substr(0, sign) + std::string(fill, '0') + text.substr(sign);
  }
  return std::string(fill, ' ') + text;
}

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

// Digits of |v| rounded HALF_UP to `precision` decimals, from the shortest representation.
std::string fixed_half_up(double v, int precision) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  const auto e = sci.find('e');
  std::string digits;
  for (std::size_t i = 0; i < e; ++i)
    if (sci[i] != '.') digits += sci[i];
  int exponent = std::atoi(sci.c_str() + e + 1);
  // digits d0 d1 d2 ... represent d0.d1d2... * 10^exponent; the integer part has exponent+1 digits.
  int int_len = exponent + 1;
  if (int_len <= 0) {
    digits = std::string(static_cast<std::size_t>(-int_len + 1), '0') + digits;
    int_len = 1;
  }
  const std::size_t keep = static_cast<std::size_t>(int_len + precision);
  if (digits.size() < keep) digits += std::string(keep - digits.size(), '0');
  bool round_up = digits.size() > keep && digits[keep] >= '5';
  digits.resize(keep);
  if (round_up) {
    int i = static_cast<int>(keep) - 1;
    for (; i >= 0; --i) {
      if (digits[static_cast<std::size_t>(i)] == '9') {
        digits[static_cast<std::size_t>(i)] = '0';
      } else {
        ++digits[static_cast<std::size_t>(i)];
        break;
      }
    }
    if (i < 0) {
      digits.insert(digits.begin(), '1');
      ++int_len;
    }
  }
  std::string out = digits.substr(0, static_cast<std::size_t>(int_len));
  if (precision > 0) out += "." + digits.substr(static_cast<std::size_t>(int_len));
  return out;
}

std::string group_thousands(const std::string& number) {
  const auto dot = number.find('.');
  std::string int_part = number.substr(0, dot);
  std::string rest = dot == std::string::npos ? "" : number.substr(dot);
  std::string out;
  for (std::size_t i = 0; i < int_part.size(); ++i) {
    if (i > 0 && (int_part.size() - i) % 3 == 0) out += ',';
    out += int_part[i];
  }
  return out + rest;
}

Expected<std::string> format_double(double v, const Spec& spec) {
  if (std::isnan(v) || std::isinf(v)) {
    std::string s =
        std::isnan(v) ? "NaN" : (v > 0 ? (spec.has('+') ? "+Infinity" : "Infinity") : "-Infinity");
    Spec no_zero = spec;
    no_zero.flags.erase(std::remove(no_zero.flags.begin(), no_zero.flags.end(), '0'),
                        no_zero.flags.end());
    return pad(s, no_zero);
  }
  const int precision = spec.precision < 0 ? 6 : spec.precision;
  std::string body;
  const char conv = static_cast<char>(spec.conversion | 0x20);
  if (conv == 'f') {
    body = fixed_half_up(v, precision);
    if (spec.has(',')) body = group_thousands(body);
  } else {
    std::string c_format = "%.";
    c_format += std::to_string(conv == 'g' && precision == 0 ? 1 : precision);
    c_format += conv == 'g' ? "#g" : "e";
    if (conv == 'g') c_format = "%#." + std::to_string(precision == 0 ? 1 : precision) + "g";
    char buf[512];
    std::snprintf(buf, sizeof buf, c_format.c_str(), std::fabs(v));
    body = buf;
    if (conv == 'g' && !body.empty() && body.back() == '.') body.pop_back();
  }
  const bool negative = std::signbit(v);
  std::string sign;
  if (negative)
    sign = spec.has('(') ? "(" : "-";
  else if (spec.has('+'))
    sign = "+";
  else if (spec.has(' '))
    sign = " ";
  std::string text = sign + body + (negative && spec.has('(') ? ")" : "");
  if (spec.conversion == 'E' || spec.conversion == 'G') text = upper(text);
  return pad(text, spec);
}

Error java_error(std::string_view exception, std::string_view detail) {
  return Error{std::string(exception) + ": " + std::string(detail)};
}

}  // namespace

std::string java_double_text(double v) {
  if (!is_integral_long(v)) return format_number(v);
  if (std::fabs(v) < 1e7) {
    if (v == 0 && std::signbit(v)) return "-0.0";
    return format_number(v) + ".0";
  }
  std::string digits = format_number(std::fabs(v));
  const int exponent = static_cast<int>(digits.size()) - 1;
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  std::string out = v < 0 ? "-" : "";
  out += digits.substr(0, 1) + "." + (digits.size() > 1 ? digits.substr(1) : "0") + "E" +
         std::to_string(exponent);
  return out;
}

Expected<std::string> java_format(std::string_view format, std::span<const Term> args) {
  std::string out;
  int next_arg = 0;
  int last_arg = -1;
  for (std::size_t i = 0; i < format.size(); ++i) {
    if (format[i] != '%') {
      out += format[i];
      continue;
    }
    Spec spec;
    std::size_t j = i + 1;
    // argument index "n$" or "<"
    std::size_t k = j;
    while (k < format.size() && std::isdigit(static_cast<unsigned char>(format[k]))) ++k;
    if (k < format.size() && format[k] == '$' && k > j) {
      spec.index = std::atoi(std::string(format.substr(j, k - j)).c_str());
      j = k + 1;
    } else if (j < format.size() && format[j] == '<') {
      spec.relative = true;
      ++j;
    }
    while (j < format.size() &&
           std::string_view("-#+ 0,(").find(format[j]) != std::string_view::npos)
      spec.flags += format[j++];
    if (j < format.size() && std::isdigit(static_cast<unsigned char>(format[j]))) {
      std::size_t w = j;
      while (j < format.size() && std::isdigit(static_cast<unsigned char>(format[j]))) ++j;
      spec.width = std::atoi(std::string(format.substr(w, j - w)).c_str());
    }
    if (j < format.size() && format[j] == '.') {
      std::size_t p = ++j;
      while (j < format.size() && std::isdigit(static_cast<unsigned char>(format[j]))) ++j;
      if (p == j)
        return java_error("java.util.UnknownFormatConversionException",
                          std::string(format.substr(i, j - i)));
      spec.precision = std::atoi(std::string(format.substr(p, j - p)).c_str());
    }
    if (j >= format.size())
      return java_error("java.util.UnknownFormatConversionException", "Conversion = '%'");
    spec.conversion = format[j];
    i = j;
    const char conv = spec.conversion;
    if (conv == 'n') {
      out += '\n';
      continue;
    }
    if (conv == '%') {
      out += pad("%", spec);
      continue;
    }
    if (std::string_view("sSbBcCdoxXeEfgGaAhH").find(conv) == std::string_view::npos)
      return java_error("java.util.UnknownFormatConversionException",
                        std::string("Conversion = '") + conv + "'");
    int index;
    if (spec.relative)
      index = last_arg;
    else if (spec.index > 0)
      index = spec.index - 1;
    else
      index = next_arg++;
    if (index < 0 || index >= static_cast<int>(args.size()))
      return java_error("java.util.MissingFormatArgumentException",
                        "Format specifier '%" + std::string(1, conv) + "'");
    last_arg = index;
    const Term& arg = args[static_cast<std::size_t>(index)];
    const char lower = static_cast<char>(conv | 0x20);
    bool flag = false;
    switch (lower) {
      case 's': {
        std::string text = arg.is_number() ? java_double_text(arg.number_value())
                                           : (is_boolean(arg, &flag) ? (flag ? "true" : "false")
                                                                     : object_text(arg, true));
        if (spec.precision >= 0 && static_cast<int>(text.size()) > spec.precision)
          text.resize(static_cast<std::size_t>(spec.precision));
        if (conv == 'S') text = upper(text);
        out += pad(text, spec);
        break;
      }
      case 'b': {
        std::string text = is_boolean(arg, &flag) ? (flag ? "true" : "false") : "true";
        if (conv == 'B') text = upper(text);
        out += pad(text, spec);
        break;
      }
      case 'h': {
        return java_error("java.util.UnknownFormatConversionException",
                          "%h is not supported by teamd");
      }
      case 'e':
      case 'f':
      case 'g':
      case 'a': {
        if (!arg.is_number())
          return java_error("java.util.IllegalFormatConversionException",
                            std::string(1, conv) + " != java.lang.String");
        if (lower == 'a')
          return java_error("java.util.UnknownFormatConversionException",
                            "%a is not supported by teamd");
        auto text = format_double(arg.number_value(), spec);
        if (!text) return text.error();
        out += *text;
        break;
      }
      default:  // c d o x: integral conversions, never valid for Jason's Double arguments
        return java_error("java.util.IllegalFormatConversionException",
                          std::string(1, conv) +
                              (arg.is_number() ? " != java.lang.Double" : " != java.lang.String"));
    }
  }
  return out;
}

}  // namespace teamd::stdlib
