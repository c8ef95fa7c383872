// The one X3 configuration shared by the grammar definitions and their instantiation:
// iterator, skipper and context types. A mismatch here shows up as link errors.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <boost/spirit/home/x3/support/utility/error_reporting.hpp>
#include <cstdint>
#include <functional>

#include "syntax/ast.h"
#include "syntax/node_arena.h"

namespace teamd::syntax {

namespace x3 = boost::spirit::x3;

using iterator_type = const char*;

// Stands in for X3's error_handler under error_handler_tag: annotate_on_success calls
// tag(), which stores byte offsets in the node instead of growing an iterator table.
struct SourceTracker {
  const char* base = nullptr;
  Arena* arena = nullptr;          // where nodes and unescaped strings go
  std::uint32_t max_depth = 2000;  // deepest term tree accepted (ParseOptions::max_nesting)
  // When set, each top-level component goes here as soon as it is parsed (and is not
  // kept in the Agent), so that a large file never has its whole tree in memory.
  const std::function<void(ast::Component&&)>* sink = nullptr;
  template <class Node>
  void tag(Node& node, iterator_type first, iterator_type last) const {
    node.id_first = static_cast<int>(first - base);
    node.id_last = static_cast<int>(last - base);
  }
  // Rules built by semantic actions hand X3's on_success no attribute; `mark` (in
  // grammar_support.h) records their start instead.
  void tag(const x3::unused_type&, iterator_type, iterator_type) const {}
};

// Skips blanks, `// ...` line comments and `/* ... */` block comments from `p`; returns
// where the next token starts. Unterminated comments are caught by the pre-scan before
// X3 runs; here they just end at the end of input. Out of line: see skipper_parser.
// Pure, so that the skips X3 makes for rules that record no position are dropped.
[[gnu::noinline, gnu::pure]] inline const char* skip_blanks_and_comments(const char* p,
                                                                         const char* last) {
  for (;;) {
    while (p != last &&
           (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == '\f' || *p == '\v'))
      ++p;
    if (last - p >= 2 && p[0] == '/' && p[1] == '/') {
      while (p != last && *p != '\n') ++p;
      continue;
    }
    if (last - p >= 2 && p[0] == '/' && p[1] == '*') {
      p += 2;
      while (p != last && !(p[0] == '*' && last - p >= 2 && p[1] == '/')) ++p;
      p = (p == last) ? last : p + 2;
      continue;
    }
    return p;
  }
}

// The skipper. X3 runs it before every token, in every rule that records a position and
// in every alternative tried, a few times per byte of source: the test that decides
// nothing is to be skipped is inlined at each of those places, the loop is not.
struct skipper_parser : x3::parser<skipper_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;

  template <class Context, class RContext, class Attribute>
  [[gnu::always_inline]] bool parse(iterator_type& first, iterator_type const& last, Context const&,
                                    RContext&, Attribute&) const {
    if (first == last || (static_cast<unsigned char>(*first) > ' ' && *first != '/')) return false;
    const char* p = skip_blanks_and_comments(first, last);
    const bool skipped = p != first;
    first = p;
    return skipped;
  }
};

inline constexpr skipper_parser skipper{};

using phrase_context_type = x3::phrase_parse_context<skipper_parser>::type;
using context_type =
    x3::context<x3::error_handler_tag, std::reference_wrapper<SourceTracker>, phrase_context_type>;

[[gnu::always_inline]] inline void skip_fast(iterator_type& first, iterator_type const& last) {
  if (first != last && (static_cast<unsigned char>(*first) <= ' ' || *first == '/'))
    first = skip_blanks_and_comments(first, last);
}

}  // namespace teamd::syntax

// X3's skip functions, for our skipper and context: inlined wherever X3 skips (GCC keeps
// the generic templates out of line, and their call costs more than the usual "nothing
// to skip").
namespace boost::spirit::x3 {
namespace detail {
template <>
[[gnu::always_inline]] inline void
skip_over<teamd::syntax::iterator_type, teamd::syntax::skipper_parser>(
    teamd::syntax::iterator_type& first, teamd::syntax::iterator_type const& last,
    teamd::syntax::skipper_parser const&) {
  teamd::syntax::skip_fast(first, last);
}
}  // namespace detail
template <>
[[gnu::always_inline]] inline void
skip_over<teamd::syntax::iterator_type, teamd::syntax::context_type>(
    teamd::syntax::iterator_type& first, teamd::syntax::iterator_type const& last,
    teamd::syntax::context_type const&) {
  teamd::syntax::skip_fast(first, last);
}
}  // namespace boost::spirit::x3
