// .substring (Jason's substring.java); S and T are strings or the printed text of terms:
//   .substring(S, T): true when S occurs in T;
//   .substring(Sub, T, Start[, End]) with Sub free and Start a number: Sub = T[Start, End)
//       (End defaults to T's length);
//   .substring(S, Sub, Start[, End]) with Sub free: Sub = S[Start, End) (an odd form that
//       Jason has too);
//   .substring(S, T, Pos[, Last]) otherwise: backtracks over the positions where S occurs
//       in T, Last being the position of the last character of that occurrence.
// Indices out of range are a Java exception in Jason (error(unknown)).
#include "stdlib/strings/strings.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {
namespace {

IaResult extract(IaCall& call, const std::u16string& text, std::size_t target) {
  const Term start_term = arg_value(call, 2);
  const int start = java_int(start_term.number_value());
  int end = static_cast<int>(text.size());
  if (call.arity() == 4) {
    const Term end_term = arg_value(call, 3);
    if (end_term.is_number()) end = java_int(end_term.number_value());
  }
  if (start < 0 || end > static_cast<int>(text.size()) || start > end) return java_exception();
  const std::u16string part =
      text.substr(static_cast<std::size_t>(start), static_cast<std::size_t>(end - start));
  return truth(unify_arg(call, target, Term::string(from_java(part))));
}

}  // namespace

void register_substring(IaRegistry& registry) {
  registry.add(".substring", [](IaCall& call) {
    if (auto error = check_arity(call, "substring", 2, 4)) return std::move(*error);
    const Term a0 = arg_value(call, 0);
    const Term a1 = arg_value(call, 1);
    const std::u16string s0 = to_java(plain_text(a0));
    const std::u16string s1 = to_java(plain_text(a1));
    if (call.arity() == 2) return truth(s1.find(s0) != std::u16string::npos);
    const Term a2 = arg_value(call, 2);
    if (a2.is_number() && a0.is_var()) return extract(call, s1, 0);
    if (a2.is_number() && a1.is_var()) return extract(call, s0, 1);
    const ArgRef position = arg_ref(call, 2);
    std::optional<ArgRef> last;
    if (call.arity() == 4) last = arg_ref(call, 3);
    std::size_t pos = 0;
    return IaResult::solutions(generator([=](Bindings& env) mutable {
      while (pos < s1.size()) {
        const std::size_t found = s1.find(s0, pos);
        if (found == std::u16string::npos) {
          pos = s1.size();
          break;
        }
        pos = found + 1;
        const Bindings::Mark mark = env.mark();
        if (!unify_ref(env, position, Term::number(static_cast<double>(found)))) continue;
        if (!last) return true;
        const double last_char = static_cast<double>(found) + static_cast<double>(s0.size()) - 1;
        if (unify_ref(env, *last, Term::number(last_char))) return true;
        env.undo(mark);
      }
      return false;
    }));
  });
}

}  // namespace teamd::stdlib
