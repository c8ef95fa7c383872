// Shared helpers of the standard library (see ia_support.h).
#include "stdlib/support/ia_support.h"

#include <cmath>
#include <limits>

#include "logic/arith.h"
#include "logic/unify.h"
#include "terms/term_print.h"

namespace teamd::stdlib {

Term arg_value(const IaCall& call, std::size_t i) {
  return instantiate(call.raw_arg(i), call.offset(), call.env());
}

bool unify_arg(const IaCall& call, std::size_t i, const Term& value) {
  return unify(call.raw_arg(i), call.offset(), value, 0, call.env());
}

bool unify_value(const IaCall& call, const Term& value, std::size_t i) {
  return unify(value, 0, call.raw_arg(i), call.offset(), call.env());
}

bool unify_arg_standalone(const IaCall& call, std::size_t i, const Term& value) {
  const std::uint32_t base = call.env().allocate(var_span(value));
  return unify(call.raw_arg(i), call.offset(), value, base, call.env());
}

ArgRef arg_ref(const IaCall& call, std::size_t i) { return {call.raw_arg(i), call.offset()}; }

bool unify_ref(Bindings& env, const ArgRef& arg, const Term& value) {
  return unify(arg.term, arg.offset, value, 0, env);
}

bool unify_ref_value(Bindings& env, const Term& value, const ArgRef& arg) {
  return unify(value, 0, arg.term, arg.offset, env);
}

IaResult wrong_argument(std::string_view action, std::string_view reason) {
  std::string msg = "Wrong argument for internal action '";
  msg += action;
  msg += "': ";
  msg += reason;
  return IaResult::error(std::move(msg), "wrong_arguments");
}

std::optional<IaResult> check_arity(const IaCall& call, std::string_view action, std::size_t min,
                                    std::size_t max) {
  if (call.arity() >= min && call.arity() <= max) return std::nullopt;
  std::string expected;
  if (min == max)
    expected = min == 1 ? " One argument is expected."
                        : " " + std::to_string(min) + " arguments are expected.";
  else
    expected =
        " From " + std::to_string(min) + " to " + std::to_string(max) + " arguments are expected.";
  std::string msg = "The internal action '";
  msg += action;
  msg += "' has not received the required number of argument(s).";
  msg += expected;
  return IaResult::error(std::move(msg), "wrong_arguments");
}

IaResult java_exception() { return IaResult::error("", "unknown"); }

IaResult jason_exception(std::string message) { return IaResult::error(std::move(message)); }

bool is_numeric(const Term& t) { return t.is_number() || is_arithmetic_expr(t); }

int java_int(double value) {
  if (std::isnan(value)) return 0;
  if (value >= static_cast<double>(std::numeric_limits<int>::max()))
    return std::numeric_limits<int>::max();
  if (value <= static_cast<double>(std::numeric_limits<int>::min()))
    return std::numeric_limits<int>::min();
  return static_cast<int>(value);
}

std::string plain_text(const Term& t) {
  if (t.is_string()) return std::string(t.string_value());
  return to_string(t);
}

namespace {

class Generator final : public SolutionSource {
 public:
  explicit Generator(std::function<bool(Bindings&)> step) : step_(std::move(step)) {}
  bool next(Bindings& env) override { return step_(env); }

 private:
  std::function<bool(Bindings&)> step_;
};

}  // namespace

std::unique_ptr<SolutionSource> generator(std::function<bool(Bindings&)> step) {
  return std::make_unique<Generator>(std::move(step));
}

std::u16string to_java(std::string_view s) {
  std::u16string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    char32_t cp = c;
    std::size_t len = 1;
    if (c >= 0xF0 && i + 3 < s.size()) {
      cp = (c & 0x07u) << 18 | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu) << 12 |
           (static_cast<unsigned char>(s[i + 2]) & 0x3Fu) << 6 |
           (static_cast<unsigned char>(s[i + 3]) & 0x3Fu);
      len = 4;
    } else if (c >= 0xE0 && i + 2 < s.size()) {
      cp = (c & 0x0Fu) << 12 | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu) << 6 |
           (static_cast<unsigned char>(s[i + 2]) & 0x3Fu);
      len = 3;
    } else if (c >= 0xC0 && i + 1 < s.size()) {
      cp = (c & 0x1Fu) << 6 | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu);
      len = 2;
    }
    i += len;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out.push_back(static_cast<char16_t>(0xD800 + (cp >> 10)));
      out.push_back(static_cast<char16_t>(0xDC00 + (cp & 0x3FF)));
    } else {
      out.push_back(static_cast<char16_t>(cp));
    }
  }
  return out;
}

std::string from_java(std::u16string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    char32_t cp = s[i];
    if (cp >= 0xD800 && cp < 0xDC00 && i + 1 < s.size() && s[i + 1] >= 0xDC00 &&
        s[i + 1] < 0xE000) {
      cp = 0x10000 + ((cp - 0xD800) << 10) + (s[i + 1] - 0xDC00);
      ++i;
    }
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }
  return out;
}

}  // namespace teamd::stdlib
