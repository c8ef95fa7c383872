// .term2string(T, S) (Jason's term2string.java):
//   T bound, S a string: true when T prints as S;
//   T bound, S free: S = T's printed text;
//   T free: T = the term parsed from S (S's content, or its printed text when it is not a
//       string); text that does not parse becomes an atom with that name.
// Both bound with S not a string: error "invalid case of term2string".
#include "stdlib/strings/strings.h"
#include "stdlib/support/ia_support.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

// Jason's ASSyntax.parseTerm, and new Atom(text) when the text does not parse.
Term parse_or_atom(const std::string& text) {
  ParseResult<Term> parsed = parse_term(text);
  if (parsed.ok()) return *parsed.value;
  return Term::atom(text);
}

}  // namespace

void register_term2string(IaRegistry& registry) {
  registry.add(".term2string", [](IaCall& call) {
    if (auto error = check_arity(call, "term2string", 2, 2)) return std::move(*error);
    const Term term = arg_value(call, 0);
    const Term text = arg_value(call, 1);
    if (!term.is_var() && text.is_string()) return truth(to_string(term) == text.string_value());
    if (!term.is_var() && text.is_var())
      return truth(unify_value(call, Term::string(to_string(term)), 1));
    if (term.is_var()) return truth(unify_arg_standalone(call, 0, parse_or_atom(plain_text(text))));
    return jason_exception("invalid case of term2string");
  });
}

}  // namespace teamd::stdlib
