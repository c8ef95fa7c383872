// .replace(S, Regex, Replacement, R) (Jason's replace.java): Java's S.replaceAll(Regex,
// Replacement), S being a string or the printed text of another term. Regex and
// Replacement must be strings (otherwise a Java cast error, error(unknown)).
#include "stdlib/lists/java_regex.h"
#include "stdlib/strings/strings.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_replace(IaRegistry& registry) {
  registry.add(".replace", [](IaCall& call) {
    if (auto error = check_arity(call, "replace", 4, 4)) return std::move(*error);
    const Term regex = arg_value(call, 1);
    const Term replacement = arg_value(call, 2);
    if (!regex.is_string() || !replacement.is_string()) return java_exception();
    auto result = java_replace_all(plain_text(arg_value(call, 0)), regex.string_value(),
                                   replacement.string_value());
    if (!result) return java_exception();
    return truth(unify_value(call, Term::string(*result), 3));
  });
}

}  // namespace teamd::stdlib
