// .puts(Text[, Result]) (Jason's puts.java): every string argument with each "#{Name}"
// replaced by the value of the plan variable Name (strings raw, other terms printed; an
// unbound variable prints its name); atoms and numbers inside #{} print themselves.
// When the last argument is an unbound variable it is unified with the text; otherwise
// the text is printed as one line.
#include "agent/action_context.h"
#include "stdlib/output/output.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// The value of the plan variable `name` of the calling intention, if the plan has one.
std::optional<Term> plan_variable(const IaCall& call, std::string_view name) {
  Intention* intention = call.intention();
  if (!intention || !intention->top() || !intention->top()->plan) return std::nullopt;
  const auto& names = intention->top()->plan->var_names;
  const AtomId id = intern(name);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == id)
      return instantiate(Term::var(static_cast<std::uint32_t>(i), id), call.offset(), call.env());
  return std::nullopt;
}

// The replacement of "#{name}", or nothing when Jason would throw.
std::optional<std::string> replacement(const IaCall& call, const std::string& name) {
  if (name.size() > 1 && name[0] == '_') {
    if (!all_digits(name.substr(1))) return std::nullopt;  // Integer.valueOf fails
    return name;
  }
  if (name[0] >= 'A' && name[0] <= 'Z') {
    if (auto value = plan_variable(call, name)) {
      if (value->is_var()) return name;
      return plain_text(*value);
    }
    return name;
  }
  if (name[0] >= '0' && name[0] <= '9') {
    if (all_digits(name)) return to_string(Term::number(std::stod(name)));
    return "#{" + name + "}";  // a parse error leaves the sequence as it was
  }
  return name;  // an atom (or "_")
}

bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

// Where the next "#{Name}" reference at or after `from` starts, and its length; the same
// leftmost matches as Jason's pattern #\{[A-Za-z0-9_]+\}.
std::optional<std::pair<std::size_t, std::size_t>> next_reference(std::string_view s,
                                                                  std::size_t from) {
  for (std::size_t at = s.find("#{", from); at != std::string_view::npos;
       at = s.find("#{", at + 1)) {
    std::size_t end = at + 2;
    while (end < s.size() && is_name_char(s[end])) ++end;
    if (end > at + 2 && end < s.size() && s[end] == '}') return std::pair{at, end + 1 - at};
  }
  return std::nullopt;
}

}  // namespace

void register_puts(IaRegistry& registry) {
  registry.add(".puts", [](IaCall& call) {
    if (auto error = check_arity(call, "puts", 1, 2)) return std::move(*error);
    if (!arg_value(call, 0).is_string())
      return wrong_argument("puts", "first argument must be a string");
    std::string text;
    for (std::size_t i = 0; i < call.arity(); ++i) {
      const Term t = arg_value(call, i);
      if (!t.is_string()) continue;
      const std::string_view s = t.string_value();
      std::size_t last = 0;
      while (auto ref = next_reference(s, last)) {
        const auto [at, length] = *ref;
        text += s.substr(last, at - last);
        auto value = replacement(call, std::string(s.substr(at + 2, length - 3)));
        if (!value) return java_exception();
        text += *value;
        last = at + length;
      }
      text += s.substr(last);
    }
    if (call.arg_is_unbound_var(call.arity() - 1))
      return truth(unify_value(call, Term::string(text), call.arity() - 1));
    call.agent().print(text);
    return IaResult::success();
  });
}

}  // namespace teamd::stdlib
