// The translation unit that instantiates the .mas2j grammar, and its entry point.
#include "syntax/mas2j_grammar.h"

#include "syntax/grammar_entry.h"
#include "syntax/mas2j_grammar_def.h"

namespace teamd::syntax {
namespace parser {
BOOST_SPIRIT_INSTANTIATE(mas_type, iterator_type, context_type)

const mas_type& mas_grammar() { return mas_rule; }

}  // namespace parser

bool parse_mas_syntax(std::string_view text, Arena& arena, ast::Mas& out, SyntaxError& error) {
  const char* const base = text.data();
  const char* const last = base + text.size();
  const char* first = base;
  SourceTracker tracker{base, &arena, 64, nullptr};
  auto const parser = x3::with<x3::error_handler_tag>(std::ref(tracker))[parser::mas_grammar()];
  try {
    if (x3::phrase_parse(first, last, parser, skipper, out)) return true;
    error = parser::make_syntax_error(base, last, first, "valid input");
  } catch (const x3::expectation_failure<iterator_type>& failure) {
    error = parser::make_syntax_error(base, last, failure.where(), failure.which());
  } catch (const std::exception& failure) {
    error.offset = 0;
    error.message = std::string("internal parser error: ") + failure.what();
  }
  return false;
}

}  // namespace teamd::syntax
