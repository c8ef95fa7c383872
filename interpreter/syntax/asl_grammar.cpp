// The one translation unit that instantiates the AgentSpeak grammar (it costs minutes
// to compile), and the plain entry points that run it.
#include "syntax/asl_grammar.h"

#include "syntax/asl_grammar_def.h"
#include "syntax/grammar_entry.h"

namespace teamd::syntax {
namespace parser {

BOOST_SPIRIT_INSTANTIATE(agent_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(term_entry_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(plan_entry_type, iterator_type, context_type)

const agent_type& agent_grammar() { return agent_rule; }
const term_entry_type& term_grammar() { return term_rule; }
const plan_entry_type& plan_grammar() { return plan_rule; }

}  // namespace parser

namespace {

// Runs `grammar` over the whole text; every failure ends as an expectation failure
// (each entry rule ends in `> eoi`), which becomes the SyntaxError.
template <class Grammar, class Attribute>
bool run(const Grammar& grammar, std::string_view text, Arena& arena, Attribute& out,
         SyntaxError& error, std::uint32_t max_depth,
         const std::function<void(ast::Component&&)>* sink = nullptr) {
  const char* const base = text.data();
  const char* const last = base + text.size();
  const char* first = base;
  SourceTracker tracker{base, &arena, max_depth, sink};
  auto const parser = x3::with<x3::error_handler_tag>(std::ref(tracker))[grammar];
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

}  // namespace

bool parse_agent_syntax(std::string_view text, Arena& arena, ast::Agent& out, SyntaxError& error,
                        std::uint32_t max_depth,
                        const std::function<void(ast::Component&&)>* sink) {
  return run(parser::agent_grammar(), text, arena, out, error, max_depth, sink);
}

bool parse_term_syntax(std::string_view text, Arena& arena, ast::Node& out, SyntaxError& error,
                       std::uint32_t max_depth) {
  return run(parser::term_grammar(), text, arena, out, error, max_depth);
}

bool parse_plan_syntax(std::string_view text, Arena& arena, ast::Plan& out, SyntaxError& error,
                       std::uint32_t max_depth) {
  return run(parser::plan_grammar(), text, arena, out, error, max_depth);
}

}  // namespace teamd::syntax
