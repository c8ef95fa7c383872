// .lower_case(S, R) and .upper_case(S, R) (Jason's lower_case.java, upper_case.java): the
// string (or the printed text of any other term) in lower / upper case. teamd maps ASCII
// letters only; Java also maps other Unicode letters.
#include "stdlib/strings/strings.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {
namespace {

IaResult change_case(IaCall& call, std::string_view name, bool to_upper) {
  if (auto error = check_arity(call, name, 2, 2)) return std::move(*error);
  std::string text = plain_text(arg_value(call, 0));
  for (char& c : text) {
    if (to_upper && c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (!to_upper && c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return truth(unify_value(call, Term::string(text), 1));
}

}  // namespace

void register_case(IaRegistry& registry) {
  registry.add(".lower_case", [](IaCall& call) { return change_case(call, "lower_case", false); });
  registry.add(".upper_case", [](IaCall& call) { return change_case(call, "upper_case", true); });
}

}  // namespace teamd::stdlib
