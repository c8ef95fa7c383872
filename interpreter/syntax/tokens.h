// Hand-written X3 primitive parsers for the tokens of the AgentSpeak grammar: atoms,
// variables, numbers, strings and binary operators. Each skips blanks once and scans
// with a plain loop, where the combinator forms re-skipped and re-tested per alternative.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <charconv>
#include <cstring>
#include <string>

#include "program/plan.h"
#include "syntax/config.h"
#include "syntax/grammar_support.h"

namespace teamd::syntax::parser {

inline bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
inline bool is_upper(char c) { return c >= 'A' && c <= 'Z'; }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_idchar(char c) { return is_lower(c) || is_upper(c) || is_digit(c) || c == '_'; }

// Where a keyword-or-identifier scan ends: identifier characters, and '.' when followed by
// one (".print", "lib.act"), starting at `p`.
inline const char* scan_dotted(const char* p, const char* last) {
  for (;;) {
    while (p != last && is_idchar(*p)) ++p;
    if (last - p >= 2 && p[0] == '.' && is_idchar(p[1])) {
      p += 2;
      continue;
    }
    return p;
  }
}

// The words that are never atoms: `not div mod if elif else for while` not followed by an
// identifier character (so "note" and "format" are atoms, "not.x" is not).
inline bool starts_with_keyword(const char* first, const char* end) {
  const auto length = static_cast<std::size_t>(end - first);
  const auto is = [&](const char* word, std::size_t n) {
    return length >= n && std::memcmp(first, word, n) == 0 && (length == n || first[n] == '.');
  };
  switch (*first) {
    case 'n':
      return is("not", 3);
    case 'd':
      return is("div", 3);
    case 'm':
      return is("mod", 3);
    case 'i':
      return is("if", 2);
    case 'e':
      return is("elif", 4) || is("else", 4);
    case 'f':
      return is("for", 3);
    case 'w':
      return is("while", 5);
    default:
      return false;
  }
}

// Token text is a view into the source (the source outlives the tree).
template <class Attribute>
void assign_text(const char* first, const char* last, Attribute& attr) {
  if constexpr (!std::is_same_v<Attribute, x3::unused_type>)
    attr = std::string_view(first, static_cast<std::size_t>(last - first));
}

// A functor: an atom `[a-z]...` or `.name`, dotted segments allowed, not a keyword; or a
// quoted atom 'any text' (kept with its quotes).
struct functor_token : x3::parser<functor_token> {
  using attribute_type = std::string_view;
  static bool const has_attribute = true;

  template <class Context, class RContext, class Attribute>
  bool parse(iterator_type& first, iterator_type const& last, Context const& context, RContext&,
             Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* p = first;
    if (p == last) return false;
    if (*p == '\'') {
      const char* close = static_cast<const char*>(
          std::memchr(p + 1, '\'', static_cast<std::size_t>(last - p - 1)));
      if (!close) return false;
      assign_text(p, close + 1, attr);
      first = close + 1;
      return true;
    }
    if (is_lower(*p)) {
      ++p;
    } else if (*p == '#' && last - p >= 2 && p[1] >= '0' && p[1] <= '9') [[unlikely]] {
      // A local namespace's name as teamd prints it (#3supp::b): read back only in front of
      // "::", so that a plan term holding one (plan terms are source text) parses again.
      ++p;
      while (p != last && is_idchar(*p)) ++p;
      if (last - p < 2 || p[0] != ':' || p[1] != ':') return false;
      assign_text(first, p, attr);
      first = p;
      return true;
    } else if (*p == '.' && last - p >= 2 && is_idchar(p[1])) {
      p += 2;
    } else {
      return false;
    }
    p = scan_dotted(p, last);
    if (starts_with_keyword(first, p)) return false;
    assign_text(first, p, attr);
    first = p;
    return true;
  }
};

// A variable name: [A-Z_] followed by identifier characters.
struct var_token : x3::parser<var_token> {
  using attribute_type = std::string_view;
  static bool const has_attribute = true;

  template <class Context, class RContext, class Attribute>
  bool parse(iterator_type& first, iterator_type const& last, Context const& context, RContext&,
             Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* p = first;
    if (p == last || !(is_upper(*p) || *p == '_')) return false;
    ++p;
    while (p != last && is_idchar(*p)) ++p;
    assign_text(first, p, attr);
    first = p;
    return true;
  }
};

// A number: digits, an optional fraction `.digits` and exponent `e[+-]digits` (each
// only when complete, so `1.` is the number 1 then '.').
struct number_token : x3::parser<number_token> {
  using attribute_type = double;
  static bool const has_attribute = true;

  template <class Context, class RContext, class Attribute>
  bool parse(iterator_type& first, iterator_type const& last, Context const& context, RContext&,
             Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* p = first;
    if (p == last || !is_digit(*p)) return false;
    while (p != last && is_digit(*p)) ++p;
    if (last - p >= 2 && p[0] == '.' && is_digit(p[1])) {
      p += 2;
      while (p != last && is_digit(*p)) ++p;
    }
    if (p != last && (*p == 'e' || *p == 'E')) {
      const char* q = p + 1;
      if (q != last && (*q == '+' || *q == '-')) ++q;
      if (q != last && is_digit(*q)) {
        while (q != last && is_digit(*q)) ++q;
        p = q;
      }
    }
    if constexpr (!std::is_same_v<Attribute, x3::unused_type>) {
      double value = 0;
      std::from_chars(first, p, value);
      attr = value;
    }
    first = p;
    return true;
  }
};

// A string "..." as Jason's lexer takes it: the escapes \n \t \r \b \f \\ \' \" and octal
// ones (\7, \77, \377); it may not span lines. Jason's value is the text as written with
// only `\n` made a newline and `\"` a quote, scanning left to right (so `\t` stays two
// characters and `\\n` is a backslash and a newline): the same here. A bad escape or a
// missing closing quote is an expectation failure at that point, named like the grammar
// rules before this parser existed. The value views the source, or the arena when an
// escape had to be replaced.
struct string_token : x3::parser<string_token> {
  using attribute_type = std::string_view;
  static bool const has_attribute = true;
  const char* escape_name;  // what a bad escape is reported as expecting
  constexpr explicit string_token(const char* name) : escape_name(name) {}

  template <class Context, class RContext, class Attribute>
  bool parse(iterator_type& first, iterator_type const& last, Context const& context, RContext&,
             Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* p = first;
    if (p == last || *p != '"') return false;
    ++p;
    const auto plain_run = [&] {
      while (p != last && *p != '"' && *p != '\\' && *p != '\n' && *p != '\r') ++p;
    };
    plain_run();
    const char* const start = first + 1;
    if (p != last && *p == '"') {  // no escapes: the text as written
      if constexpr (!std::is_same_v<Attribute, x3::unused_type>)
        attr = std::string_view(start, static_cast<std::size_t>(p - start));
      first = p + 1;
      return true;
    }
    std::string value(start, p);
    const auto is_octal = [](char c) { return c >= '0' && c <= '7'; };
    while (p != last && *p == '\\') {
      const char* const escape = p++;
      const char e = p == last ? '\0' : *p;
      if (e == 'n' || e == '"') {
        value.push_back(e == 'n' ? '\n' : '"');
        ++p;
      } else if (e == '\\' && p + 1 != last && p[1] == 'n') {
        value += "\\\n";  // Jason's replacement pairs the second backslash with the n
        p += 2;
      } else if (e == 't' || e == 'r' || e == 'b' || e == 'f' || e == '\\' || e == '\'') {
        value.append(escape, p + 1);
        ++p;
      } else if (is_octal(e)) {
        const char* end = p + 1;
        for (int more = e <= '3' ? 2 : 1; more > 0 && end != last && is_octal(*end); --more) ++end;
        value.append(escape, end);
        p = end;
      } else {
        boost::throw_exception(x3::expectation_failure<iterator_type>(p, escape_name));
      }
      const char* run = p;
      plain_run();
      value.append(run, p);
    }
    if (p == last || *p != '"')
      boost::throw_exception(x3::expectation_failure<iterator_type>(p, x3::what(x3::lit('"'))));
    first = p + 1;
    if constexpr (!std::is_same_v<Attribute, x3::unused_type>)
      attr = x3::get<x3::error_handler_tag>(context).get().arena->keep(value);
    return true;
  }
};

// A binary operator of a term, after its left operand. Jason's tokens, tried in the
// order of the former alternatives: `|` (not `||` `|&`, which start fork operators),
// `&`, `=..` `==` `=` `\==` `<=` `<` (not `<-` `<:`) `>=` `>`, then the arithmetic ones
// `**` `*` `/` `div` `mod` `+` `-`. With arithmetic_only, just the last group.
template <bool arithmetic_only>
struct operator_token : x3::parser<operator_token<arithmetic_only>> {
  using attribute_type = Op;
  static bool const has_attribute = true;

  template <class Context, class RContext, class Attribute>
  bool parse(iterator_type& first, iterator_type const& last, Context const& context, RContext&,
             Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* p = first;
    if (p == last) return false;
    const auto next_is = [&](std::size_t k, char c) {
      return last - p > static_cast<std::ptrdiff_t>(k) && p[k] == c;
    };
    Op op;
    std::size_t length = 1;
    switch (*p) {
      case '*':
        if (next_is(1, '*')) {
          op = Op::pow;
          length = 2;
        } else {
          op = Op::mul;
        }
        break;
      case '/':
        op = Op::div;
        break;
      case '+':
        op = Op::add;
        break;
      case '-':
        op = Op::sub;
        break;
      case 'd':
      case 'm':
        if (last - p < 3 || std::memcmp(p, *p == 'd' ? "div" : "mod", 3) != 0 ||
            (last - p > 3 && is_idchar(p[3])))
          return false;
        op = *p == 'd' ? Op::int_div : Op::mod;
        length = 3;
        break;
      default:
        if constexpr (arithmetic_only) {
          return false;
        } else {
          switch (*p) {
            case '|':
              if (next_is(1, '|') || next_is(1, '&')) return false;
              op = Op::or_;
              break;
            case '&':
              op = Op::and_;
              break;
            case '=':
              if (next_is(1, '.') && next_is(2, '.')) {
                op = Op::univ;
                length = 3;
              } else if (next_is(1, '=')) {
                op = Op::eq;
                length = 2;
              } else {
                op = Op::unify;
              }
              break;
            case '\\':
              if (!(next_is(1, '=') && next_is(2, '='))) return false;
              op = Op::ne;
              length = 3;
              break;
            case '<':
              if (next_is(1, '=')) {
                op = Op::le;
                length = 2;
              } else if (next_is(1, '-') || next_is(1, ':')) {
                return false;
              } else {
                op = Op::lt;
              }
              break;
            case '>':
              if (next_is(1, '=')) {
                op = Op::ge;
                length = 2;
              } else {
                op = Op::gt;
              }
              break;
            default:
              return false;
          }
        }
    }
    if constexpr (!std::is_same_v<Attribute, x3::unused_type>) attr = op;
    first = p + length;
    return true;
  }
};

// The start of a literal, before its functor: takes `::` (the module's namespace: sets the
// literal's has_ns) and a strong negation `~` (setting the literal's flag); refuses `~Var`
// (the negated_variable rule's). Fails only there.
struct literal_start_token : x3::parser<literal_start_token> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;

  template <class Context, class RContext, class Attribute>
  bool parse(iterator_type& first, iterator_type const& last, Context const& context,
             RContext& rcontext, Attribute&) const {
    x3::skip_over(first, last, context);
    if (last - first >= 2 && first[0] == ':' && first[1] == ':') {
      first += 2;
      if constexpr (!std::is_same_v<std::remove_cv_t<RContext>, x3::unused_type>)
        rcontext.has_ns = true;
    }
    if (first == last || *first != '~') return true;
    // ~X: not a literal, the negated_variable rule's (see asl_grammar_def.h).
    const char* after = skip_blanks(first + 1, last);
    if (after != last && (is_upper(*after) || *after == '_')) return false;
    ++first;
    if constexpr (!std::is_same_v<std::remove_cv_t<RContext>, x3::unused_type>)
      rcontext.negated = true;
    return true;
  }

 private:
  [[noreturn]] static void reject_at(const char* where, const char* message) {
    boost::throw_exception(
        x3::expectation_failure<iterator_type>(where, std::string(1, message_marker) + message));
  }
};

inline constexpr literal_start_token literal_start{};
inline constexpr functor_token functor_chars{};
inline constexpr var_token var_chars{};
inline constexpr number_token number_chars{};
inline constexpr operator_token<false> any_operator{};
inline constexpr operator_token<true> arithmetic_operator{};

}  // namespace teamd::syntax::parser
