// .at(When, Event) (Jason's at.java): posts Event ({+!g}, {+b}, a trigger string) as an
// external event after the time When gives: "now +N" (milliseconds), "now +N ms|s|m|h|d"
// (or second(s), minute(s), hour(s), day(s)), on the MAS clock.
#include <charconv>
#include <cstdint>
#include <string>

#include "agent/action_context.h"
#include "agent/plan_text.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/timing/timing.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

// Jason's Integer.parseInt: the whole text is an optionally signed int.
std::optional<double> java_int_text(const std::string& text) {
  std::string digits = text;
  if (!digits.empty() && digits[0] == '+') digits.erase(0, 1);
  std::int64_t value = 0;  // wider than Java's int on every target (long is 32 bits on ARM32)
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() ||
      value > 2147483647LL || value < -2147483648LL)
    return std::nullopt;
  return static_cast<double>(value);
}

// The delay in ms, or nullopt when Jason "did not parse correctly".
std::optional<double> delay_ms(std::string when) {
  when = trim(when.substr(3));
  if (when.empty() || when[0] != '+') return std::nullopt;
  when = trim(when.substr(1));
  const std::size_t space = when.find(' ');
  if (space == std::string::npos || space == 0) return java_int_text(when);
  auto amount = java_int_text(when.substr(0, space));
  if (!amount) return std::nullopt;
  const std::string unit = trim(when.substr(space));
  auto is = [&](const char* letter, const char* word) {
    return unit == letter || unit.rfind(word, 0) == 0;
  };
  double ms = *amount;
  if (is("s", "second")) ms *= 1000;
  if (is("m", "minute")) ms *= 1000.0 * 60;
  if (is("h", "hour")) ms *= 1000.0 * 60 * 60;
  if (is("d", "day")) ms *= 1000.0 * 60 * 60 * 24;
  return ms;
}

IaResult at(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "at", 2, 2)) return std::move(*error);
  const Term when = call.arg(0);
  if (!when.is_string()) return stdlib::wrong_argument("at", "first argument must be a string");
  const std::string text(when.string_value());
  if (text.rfind("now", 0) != 0)
    return stdlib::jason_exception("The time parameter ('" + text +
                                   "') of the internal action 'at' is not implemented!");
  auto ms = delay_ms(text);
  if (!ms)
    return stdlib::jason_exception("The time parameter ('" + to_string(when) +
                                   "') of the internal action 'at' did not parse correctly!");
  auto trigger = trigger_from_term(call.arg(1));
  if (!trigger) return stdlib::wrong_argument("at", "second argument must be an event, e.g. {+!g}");
  Trigger event = *trigger;
  call.agent().after(*ms < 0 ? 0 : *ms,
                     [event](ActionContext& agent) { agent.add_external_event(event); });
  return IaResult::success();
}

}  // namespace

void register_at(IaRegistry& registry) { registry.add(".at", at); }

}  // namespace teamd
