// Pieces shared by the .asl and .mas2j X3 grammars: the reject parser for constructs we
// refuse with a message, keyword and identifier-character helpers, and the translation
// of an expectation failure into a SyntaxError. Included by grammar definitions only.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <cctype>
#include <string>
#include <type_traits>

#include "syntax/config.h"
#include "syntax/grammar_entry.h"

namespace teamd::syntax::parser {

// Marks an expectation "which" that is a whole message rather than a thing expected.
inline constexpr char message_marker = '\x01';

// Fails the parse at the current position with `message` (after skipping blanks), as
// an expectation failure, so that "not supported" errors point at the construct.
struct reject_parser : x3::parser<reject_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;
  const char* message;
  constexpr explicit reject_parser(const char* m) : message(m) {}

  template <class Iterator, class Context, class RContext, class Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext&,
             Attribute&) const {
    x3::skip_over(first, last, context);
    boost::throw_exception(
        x3::expectation_failure<Iterator>(first, std::string(1, message_marker) + message));
  }
};
constexpr reject_parser reject(const char* message) { return reject_parser(message); }

// Fails with "expected <what> but found ..." at the current position: the end of an
// alternative whose branches are not named rules (X3 would name them by C++ type).
struct expected_parser : reject_parser {
  constexpr explicit expected_parser(const char* what) : reject_parser(what) {}
  template <class Iterator, class Context, class RContext, class Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext&,
             Attribute&) const {
    x3::skip_over(first, last, context);
    boost::throw_exception(x3::expectation_failure<Iterator>(first, message));
  }
};
constexpr expected_parser expected(const char* what) { return expected_parser(what); }

// Records the start offset (after blanks) in the enclosing rule's attribute. X3 gives
// annotate_on_success nothing to tag for rules whose value is built in semantic actions,
// so those rules begin with `mark`.
struct mark_parser : x3::parser<mark_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;

  template <class Iterator, class Context, class RContext, class Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext& rcontext,
             Attribute&) const {
    x3::skip_over(first, last, context);
    if constexpr (std::is_base_of_v<x3::position_tagged, std::remove_cv_t<RContext>>) {
      rcontext.id_first =
          static_cast<int>(first - x3::get<x3::error_handler_tag>(context).get().base);
    }
    return true;
  }
};
inline constexpr mark_parser mark{};

// Records, in a plan's `code_at`, the offset of the token after its trigger (':', '<:', '<-'
// or '.'): Jason's line of a plan without a label.
struct code_mark_parser : x3::parser<code_mark_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;

  template <class Iterator, class Context, class RContext, class Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext& rcontext,
             Attribute&) const {
    x3::skip_over(first, last, context);
    if constexpr (requires { rcontext.code_at; }) {
      rcontext.code_at =
          static_cast<std::uint32_t>(first - x3::get<x3::error_handler_tag>(context).get().base);
    }
    return true;
  }
};
inline constexpr code_mark_parser code_mark{};

inline auto const idchar = x3::char_("a-zA-Z0-9_");

// A keyword: the word not followed by an identifier character ("for" but not "format").
inline auto kw(const char* word) { return x3::lexeme[x3::lit(word) >> !idchar]; }

// Skips blanks and comments from `p`, for reporting the position of the next token.
inline const char* skip_blanks(const char* p, const char* last) {
  return skip_blanks_and_comments(p, last);
}

// "expected ')' but found ';'" from an X3 expectation failure.
inline SyntaxError make_syntax_error(const char* base, const char* last, const char* where,
                                     const std::string& which) {
  const char* at = skip_blanks(where, last);
  SyntaxError error;
  error.offset = static_cast<std::uint32_t>(at - base);
  if (!which.empty() && which[0] == message_marker) {
    error.message = which.substr(1);
    return error;
  }
  std::string expected = which;
  if (expected.size() >= 2 && expected.front() == '"' && expected.back() == '"')
    expected = "'" + expected.substr(1, expected.size() - 2) + "'";
  if (expected == "eoi") expected = "the end of the input";
  if (expected.find("boost") != std::string::npos || expected.empty()) expected = "valid input";
  std::string found;
  if (at == last) {
    found = "the end of the input";
  } else {
    // The word at the error ("b", ".print"), or else its one character.
    const auto word_char = [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    };
    const char* end = at;
    if (*end == '.' && end + 1 != last && word_char(end[1])) ++end;
    while (end != last && end - at < 24 && word_char(*end)) ++end;
    if (end == at) ++end;
    found = "'" + std::string(at, end) + "'";
  }
  error.message = "expected " + expected + " but found " + found;
  return error;
}

}  // namespace teamd::syntax::parser

namespace boost::spirit::x3 {
// X3 names a parser with a semantic action by its C++ type; name it by its subject
// instead, so that `> rule[action]` reports "expected <rule name>".
template <class Subject, class Action>
struct get_info<action<Subject, Action>> {
  using result_type = std::string;
  std::string operator()(const action<Subject, Action>& parser) const {
    return what(parser.subject);
  }
};
}  // namespace boost::spirit::x3
