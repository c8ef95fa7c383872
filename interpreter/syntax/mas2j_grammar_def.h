// Definitions of the .mas2j grammar (Jason's MAS2JavaParser.jj), sections in any order:
//   MAS name { infrastructure: C  environment: C [at "h"]  executionControl: C
//              agents: name [file] [opt=value, ...] (agentArchClass C | agentClass C |
//                      beliefBaseClass C | #N | at "h")* ; ...
//              classpath: "p"; ...  aslSourcePath: "p"; ... }
// where C is a dotted class name with optional arguments.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <boost/spirit/home/x3/support/utility/annotate_on_success.hpp>

#include "syntax/ast.h"
#include "syntax/ast_adapted.h"
#include "syntax/grammar_support.h"
#include "syntax/mas2j_grammar.h"

namespace teamd::syntax::parser::mas {

using x3::_attr;
using x3::_val;
using x3::lexeme;
using x3::lit;
using x3::raw;

struct mas_value_class : x3::annotate_on_success {};
struct mas_class_term_class : x3::annotate_on_success {};
struct mas_agent_class : x3::annotate_on_success {};
struct mas_section_class : x3::annotate_on_success {};

x3::rule<class ident_class, std::string> const ident = "a name";
x3::rule<class dotted_class, std::string> const dotted = "a class name";
x3::rule<class mas_string_class, std::string> const string_body = "a string";
x3::rule<class mas_escape_class, char> const escape = "an escape sequence";
x3::rule<mas_value_class, ast::Node> const value = "a value";
x3::rule<mas_class_term_class, ast::Node> const class_term = "a class name";
x3::rule<class option_class, ast::MasOption> const option = "an option (name=value)";
x3::rule<class options_class, std::vector<ast::MasOption>> const options = "'['";
x3::rule<class file_name_class, std::string> const file_name = "a file name";
x3::rule<mas_agent_class, ast::MasAgent> const agent = "an agent declaration";
x3::rule<mas_section_class, ast::MasSection> const section = "a section";
x3::rule<class semicolon_class> const semicolon = "';'";
x3::rule<class colon_class> const colon = "':'";
x3::rule<class mas_end_class> const end_of_project = "the end of the file";
x3::rule<class section_start_class> const section_start =
    "a section (infrastructure, environment, executionControl, agents, classpath, aslSourcePath) "
    "or '}'";

// Node text and children live in the tracker's arena.
template <class Context>
Arena& mas_arena(const Context& ctx) {
  return *x3::get<x3::error_handler_tag>(ctx).get().arena;
}
template <class Context>
ast::Node mas_string_node(const Context& ctx, const std::string& text) {
  ast::Node node;
  node.kind = ast::NodeKind::string;
  node.text = mas_arena(ctx).keep(text);
  return node;
}
auto const set_text = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::literal;
  _val(ctx).text = mas_arena(ctx).keep(_attr(ctx));
};
auto const push_value = [](auto& ctx) {
  _val(ctx).args.push_back(mas_arena(ctx).make(_attr(ctx)));
};
auto const set_number = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::number;
  _val(ctx).number = _attr(ctx);
};
auto const set_negative = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::number;
  _val(ctx).number = -_attr(ctx);
};
auto const set_string = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::string;
  _val(ctx).text = mas_arena(ctx).keep(_attr(ctx));
};
auto const set_list = [](auto& ctx) { _val(ctx).kind = ast::NodeKind::list; };
auto const assign = [](auto& ctx) { _val(ctx) = std::move(_attr(ctx)); };
inline auto set_key(const char* key) {
  return [key](auto& ctx) { _val(ctx).key = key; };
}
auto const set_section_value = [](auto& ctx) { _val(ctx).value = std::move(_attr(ctx)); };
auto const push_section_string = [](auto& ctx) {
  _val(ctx).value.kind = ast::NodeKind::list;
  _val(ctx).value.args.push_back(mas_arena(ctx).make(mas_string_node(ctx, _attr(ctx))));
};
auto const set_at = [](auto& ctx) {
  _val(ctx).value.annots.push_back(mas_arena(ctx).make(mas_string_node(ctx, _attr(ctx))));
};
auto const set_name = [](auto& ctx) { _val(ctx).name = std::move(_attr(ctx)); };
auto const set_file = [](auto& ctx) { _val(ctx).file = std::move(_attr(ctx)); };
auto const set_options = [](auto& ctx) { _val(ctx).options = std::move(_attr(ctx)); };
inline auto push_setting(const char* key) {
  return [key](auto& ctx) {
    _val(ctx).settings.push_back(ast::MasOption{key, std::move(_attr(ctx))});
  };
}
auto const push_host = [](auto& ctx) {
  _val(ctx).settings.push_back(ast::MasOption{"at", mas_string_node(ctx, _attr(ctx))});
};
auto const set_instances = [](auto& ctx) {
  _val(ctx).instances = static_cast<int>(_attr(ctx));
  _val(ctx).numbered = true;
};
auto const push_agent = [](auto& ctx) { _val(ctx).agents.push_back(std::move(_attr(ctx))); };
auto const push_section = [](auto& ctx) { _val(ctx).sections.push_back(std::move(_attr(ctx))); };

auto const section_keyword = kw("infrastructure") | kw("environment") | kw("executionControl") |
                             kw("agents") | kw("classpath") | kw("aslSourcePath") |
                             kw("directives");
auto const agent_keyword =
    kw("agentArchClass") | kw("agentClass") | kw("beliefBaseClass") | kw("at");

auto const ident_def = raw[lexeme[x3::char_("a-zA-Z_") >> *idchar]];
auto const dotted_def =
    raw[lexeme[x3::char_("a-zA-Z_") >> *idchar >> *('.' >> x3::char_("a-zA-Z_") >> *idchar)]];
struct escapes_table : x3::symbols<char> {
  escapes_table() {
    add("n", '\n')("t", '\t')("r", '\r')("b", '\b')("f", '\f')("\\", '\\')("\"", '"')("'", '\'');
  }
};
inline const escapes_table escapes;
auto const escape_def = escapes;
auto const string_body_def = lexeme['"' >> *(('\\' > escape) | ~x3::char_("\"\\\n\r")) > '"'];
// '0'..'9' by value: x3::digit calls isdigit(), which asserts on (and is undefined for)
// the negative chars of UTF-8 bytes (found by fuzz_message).
auto const ascii_digit = x3::char_('0', '9');
auto const value_def = mark >> ((&ascii_digit >> x3::double_[set_number]) |
                                (lit('-') > x3::double_[set_negative]) | string_body[set_string] |
                                (lit('[')[set_list] > -(value[push_value] % ',') > ']') |
                                class_term[assign]);
auto const class_term_def = mark >>
                            (dotted[set_text] >> -(lit('(') > -(value[push_value] % ',') > ')'));
auto const option_def = ident > '=' > value;
auto const options_def = lit('[') > (option % ',') > ']';
auto const file_name_def =
    string_body | (raw[lexeme[+x3::char_("a-zA-Z0-9_./\\\\-")]] - agent_keyword);
auto const semicolon_def = lit(';');
auto const colon_def = lit(':');
auto const agent_def = mark >>
                       ((ident - section_keyword)[set_name] >> !lit(':') >> -file_name[set_file] >>
                        -options[set_options] >>
                        *((kw("agentArchClass") > class_term[push_setting("agentArchClass")]) |
                          (kw("agentClass") > class_term[push_setting("agentClass")]) |
                          (kw("beliefBaseClass") > class_term[push_setting("beliefBaseClass")]) |
                          (lit('#') > x3::uint_[set_instances]) |
                          (kw("at") > string_body[push_host])) > semicolon);
auto const class_section = [](const char* key) {
  return (kw(key)[set_key(key)] > colon > class_term[set_section_value]) >>
         -(kw("at") > string_body[set_at]);
};
auto const path_section = [](const char* key) {
  return kw(key)[set_key(key)] > colon >>
         (+(string_body[push_section_string] > semicolon) | expected("a string"));
};
auto const section_def = mark >> (class_section("infrastructure") | class_section("environment") |
                                  class_section("executionControl") | path_section("classpath") |
                                  path_section("aslSourcePath") |
                                  (&kw("directives") >>
                                   reject("the directives: section is not supported")));
auto const section_start_def = x3::eps >>
                               (&ident >> reject("unknown section: expected infrastructure, "
                                                 "environment, executionControl, agents, "
                                                 "classpath or aslSourcePath") |
                                &lit('}'));
auto const end_of_project_def = x3::eoi;
BOOST_SPIRIT_DEFINE(ident, dotted, string_body, escape, value, class_term, option, options,
                    file_name, agent, section, semicolon, colon, section_start, end_of_project)

}  // namespace teamd::syntax::parser::mas

namespace teamd::syntax::parser {

mas_type const mas_rule = "a MAS project";
auto const mas_rule_def = mark >>
                          ((kw("MAS") | expected("'MAS'")) > mas::ident[mas::set_name] > '{' >
                           *((kw("agents") > mas::colon > *mas::agent[mas::push_agent]) |
                             mas::section[mas::push_section]) > mas::section_start > '}' >
                           mas::end_of_project);

BOOST_SPIRIT_DEFINE(mas_rule)

}  // namespace teamd::syntax::parser
