// Definitions of the AgentSpeak (Jason 3) grammar in Spirit X3: lexemes, terms and
// expressions, plan bodies, plans and agent files. Follows Jason's AS2JavaParser.jj:
// `|` and `&` and `**` right-associative; `not` applies to a relational expression;
// relational operators do not chain; `+ -` and `* / div mod` left-associative.
// Commit points use `>` so that errors are reported where they happen.
#pragma once

#include <boost/fusion/include/at_c.hpp>
#include <boost/spirit/home/x3.hpp>
#include <boost/spirit/home/x3/support/utility/annotate_on_success.hpp>
#include <charconv>

#include "syntax/asl_grammar.h"
#include "syntax/asl_grammar_actions.h"
#include "syntax/ast.h"
#include "syntax/ast_adapted.h"
#include "syntax/grammar_support.h"
#include "syntax/tokens.h"

namespace teamd::syntax::parser {

using x3::lexeme;
using x3::lit;
using x3::raw;

// ---- Rule ids: every node-building rule records its source range. -----------------
struct term_class : x3::annotate_on_success {};
struct arith_class : x3::annotate_on_success {};
struct unary_class : x3::annotate_on_success {};
struct primary_class : x3::annotate_on_success {};
struct number_class : x3::annotate_on_success {};
struct string_class : x3::annotate_on_success {};
struct literal_class : x3::annotate_on_success {};
struct var_class : x3::annotate_on_success {};
struct list_class : x3::annotate_on_success {};
struct plan_term_class : x3::annotate_on_success {};
struct step_class : x3::annotate_on_success {};
struct group_class : x3::annotate_on_success {};
struct fork_and_class : x3::annotate_on_success {};
struct fork_or_class : x3::annotate_on_success {};
struct statement_class : x3::annotate_on_success {};
struct trigger_class : x3::annotate_on_success {};
struct label_class : x3::annotate_on_success {};
struct plan_class : x3::annotate_on_success {};
struct clause_class : x3::annotate_on_success {};
struct goal_class : x3::annotate_on_success {};
struct directive_class : x3::annotate_on_success {};
struct agent_class {};
struct term_entry_class {};
struct plan_entry_class : x3::annotate_on_success {};

// ---- Rules, with the names that appear in "expected ..." messages. -----------------
x3::rule<class functor_class, std::string_view> const functor_name = "an atom";
x3::rule<class var_name_class, std::string_view> const var_name = "a variable";
x3::rule<class string_body_class, std::string_view> const string_body = "a string";
x3::rule<number_class, ast::Node> const number = "a number";
x3::rule<string_class, ast::Node> const string_lit = "a string";
x3::rule<term_class, ast::Node> const term = "a term";
x3::rule<class term_items_class, actions::ExprBuilder> const term_items = "a term";
x3::rule<arith_class, ast::Node> const arith = "a term";
x3::rule<class arith_items_class, actions::ExprBuilder> const arith_items = "a term";
x3::rule<unary_class, ast::Node> const unary = "a term";
x3::rule<primary_class, ast::Node> const primary = "a term";
x3::rule<class signed_primary_class, ast::Node> const signed_primary = "a term";
x3::rule<class binop_class, Op> const binop = "an operator";
x3::rule<class arith_op_class, Op> const arith_op = "an operator";
x3::rule<class args_class, ast::NodeList> const args = "a term";
x3::rule<literal_class, ast::Node> const literal = "a literal";
x3::rule<var_class, ast::Node> const variable = "a variable";
x3::rule<class negated_variable_class, ast::Node> const negated_variable = "a variable";
x3::rule<class goal_literal_class, ast::Node> const goal_literal = "a literal";
x3::rule<list_class, ast::Node> const list = "a list";
x3::rule<class list_tail_class, ast::Node> const list_tail = "a list tail (a variable or a list)";
x3::rule<plan_term_class, ast::Node> const plan_term = "a plan term";
x3::rule<class clause_end_class> const clause_end = "'.'";
x3::rule<class plan_end_class> const plan_end = "'.'";
x3::rule<class step_end_class> const step_end = "';'";
x3::rule<class body_end_class> const body_end = "the end of the body";
x3::rule<class body_class, ast::Body> const body = "a plan body";
x3::rule<class block_class, ast::Body> const block = "'{'";
x3::rule<class cond_block_class, ast::Branch> const cond_block = "'('";
x3::rule<step_class, ast::Step> const body_formula = "a body formula";
x3::rule<group_class, ast::Step> const group = "a body formula";
x3::rule<fork_and_class, ast::Step> const fork_and = "a body formula";
x3::rule<fork_or_class, ast::Step> const fork_or = "a body formula";
x3::rule<statement_class, ast::Step> const statement = "a statement";
x3::rule<class body_element_class, ast::Step> const body_element = "a body formula";
x3::rule<label_class, ast::Node> const plan_label = "a plan label";
x3::rule<trigger_class, ast::Trigger> const trigger = "a triggering event";
x3::rule<class goal_state_type_class, char> const goal_state_type = "'!' or '?' (^!g, ^?g)";
x3::rule<plan_class, ast::Plan> const plan = "a plan";
x3::rule<clause_class, ast::Clause> const clause = "a belief or rule";
x3::rule<goal_class, ast::Goal> const initial_goal = "an initial goal";
x3::rule<directive_class, ast::Directive> const directive = "a directive";
x3::rule<class end_of_agent_class> const end_of_agent =
    "a belief, rule, initial goal, plan or directive";
x3::rule<class end_of_text_class> const end_of_text = "the end of the text";
agent_type const agent_rule = "an agent";
term_entry_type const term_rule = "a term";
plan_entry_type const plan_rule = "a plan";

// ---- Lexemes (hand-written X3 primitives, see tokens.h) -------------------------------
auto const functor_name_def = functor_chars;
auto const var_name_def = var_chars;
auto const number_def = mark >> number_chars[actions::make_number];
auto const string_body_def = string_token("an escape sequence (\\n \\t \\\" \\\\ ...)");
auto const string_lit_def = mark >> (string_body[actions::make_string]);

// After `ns::` or `NS::`: the literal (maybe ~negated) or a variable.
auto const ns_rest = (lit('~')[actions::set_negated] > functor_name[actions::set_functor]) |
                     functor_name[actions::set_functor] | var_name[actions::set_var] |
                     expected("a literal or a variable after '::'");
auto const ns_suffix = lexeme[lit("::") >> !lit(':')][actions::functor_to_ns] > ns_rest;
auto const clause_end_def = lexeme['.' >> !idchar];
auto const plan_end_def = clause_end;

// ---- Terms and expressions ------------------------------------------------------------
// A term is `[not]* unary (operator [not]* unary)*`, built by precedence in one action
// (see ExprBuilder); list elements are arithmetic only, since '|' there starts the tail.
auto const arith_op_def = arithmetic_operator;
auto const binop_def = any_operator;
// Not a rule: its actions must reach term_items' builder as _val.
auto const operand = *kw("not")[actions::on_not] >> unary[actions::on_operand];
auto const term_items_def = operand >>
                            *(binop[actions::on_operator] >> (operand | expected("a term")));
auto const term_def = term_items[actions::finish_expr];
auto const arith_items_def = unary[actions::on_operand] >>
                             *(arith_op[actions::on_operator] > unary[actions::on_operand]);
auto const arith_def = arith_items[actions::finish_expr];
// No attribute-bearing action at the top of these alternatives, so that X3 passes the
// rule's node straight down instead of building and moving a temporary per level.
auto const signed_primary_def = x3::char_("+-")[actions::set_sign] > primary[actions::apply_sign];
auto const unary_def = signed_primary | primary;
// Each alternative is guarded by its first character, so a failing one leaves the node
// untouched for the next.
auto const primary_def = (&x3::char_("a-z.':~#") >> literal) | (&x3::char_("A-Z_") >> variable) |
                         (&x3::char_('0', '9') >> number) | (&lit('"') >> string_lit) |
                         (&lit('[') >> list) | (&lit('{') >> plan_term) | (lit('(') >> term > ')') |
                         (&lit('~') >> negated_variable);

auto const args_def = term[actions::push_item] >> *(',' > term[actions::push_item]);
auto const literal_def = mark >> literal_start >>
                         ((functor_name[actions::set_functor] >> -ns_suffix) |
                          (actions::after_abstract_ns >> var_name[actions::set_var])) >>
                         -(lit('(') > args[actions::set_args] > ')') >>
                         -(&lit('[') >> list[actions::set_annots]);
// ~X, ~X[a]: tried after literal and variable, so that neither pays for it.
auto const negated_variable_def = mark >>
                                  (lit('~')[actions::set_negated] >> var_name[actions::set_var] >>
                                   -(&lit('[') >> list[actions::set_annots]));
auto const variable_def = mark >> (var_name[actions::set_var] >>
                                   -(ns_suffix >> -(lit('(') > args[actions::set_args] > ')')) >>
                                   -(&lit('[') >> list[actions::set_annots]));
auto const goal_literal_def = literal | variable | negated_variable;
auto const list_def = mark >> (lit('[')[actions::set_list] >> -(arith[actions::push_arg] % ',') >>
                               -(lit('|') > list_tail[actions::set_tail]) > ']');
auto const list_tail_def = variable | list;

// {+!g <- ...} and {+!g}: a plan or trigger, kept as source text; { !a; !b }: a body.
auto const plan_in_term = -plan_label >> trigger >> -(lit(':') > term) >> -(lit("<-") > body);
// {a :- b & c}: a rule as a term, ":-"(Head, Body) in the enclosing plan's variables.
auto const rule_in_term = &(lit('{') >> goal_literal >> lit(":-")) >>
                          lit('{') >> goal_literal[actions::push_arg] >>
                          lit(":-")[actions::set_rule_term] > term[actions::push_arg] > '}';
auto const plan_term_def = mark >>
                           (raw[lit('{') >> plan_in_term >> '}'][actions::make_plan_term] |
                            rule_in_term | raw[lit('{') > -body > '}'][actions::make_body_term]);

// ---- Plan bodies ------------------------------------------------------------------------
auto const body_end_def = lit('}') | lit(')') | clause_end | x3::eoi;
auto const step_end_def = lit(';') | &body_end;
// Steps go straight into the body and forks are built as their branches arrive: no
// vector of candidate steps per body formula.
auto const body_def =
    x3::omit[body_element[actions::push_step]] >> *x3::omit[body_element[actions::push_step]];
auto const statement_start = kw("if") | kw("while") | kw("for");
auto const body_element_def = (&statement_start >> statement >> -lit(';')) | (fork_or > step_end);
auto const fork_or_def =
    fork_and[actions::assign] >>
    *x3::omit[lit("|||") > fork_and[actions::add_fork_branch(StepKind::fork_or)]];
auto const fork_and_def =
    body_formula[actions::assign] >>
    *x3::omit[lit("|&|") > body_formula[actions::add_fork_branch(StepKind::fork_and)]];
auto const group_follow = lit(';') | lit("|&|") | lit("|||") | body_end;
auto const group_def = mark >> ((lit('(') >> body >> ')' >> &group_follow)[actions::make_group]);
struct body_prefix_table : x3::symbols<StepKind> {
  body_prefix_table() {
    add("!!", StepKind::achieve_new_focus)("!", StepKind::achieve)("?", StepKind::test)(
        "++", StepKind::add_belief_new_focus)("+<", StepKind::add_belief_front)(
        "+>", StepKind::add_belief_end)("+", StepKind::add_belief)("-+", StepKind::replace_belief)(
        "--", StepKind::remove_belief_new_focus)("-", StepKind::remove_belief);
  }
};
inline const body_prefix_table body_prefix;
auto const body_formula_def = mark >> ((body_prefix[actions::set_step_kind] >
                                        term[actions::set_step_term]) |
                                       (&lit('(') >> group[actions::assign]) |
                                       term[actions::make_step(StepKind::action)]);
auto const block_def = lit('{') > -body[actions::assign] > '}';
auto const cond_block_def =
    lit('(') > term[actions::set_condition] > ')' > block[actions::set_branch_body];
auto const statement_def =
    mark >> (((kw("if")[actions::set_kind(StepKind::if_)] > cond_block[actions::push_branch]) >>
              *(kw("elif") > cond_block[actions::push_branch]) >>
              -(kw("else") > block[actions::set_else])) |
             (kw("while")[actions::set_kind(StepKind::while_)] > cond_block[actions::push_branch]) |
             (kw("for")[actions::set_kind(StepKind::for_)] > cond_block[actions::push_branch]));

// ---- Plans, clauses, directives, agents ---------------------------------------------------
// A variable label (@L, @L[a]) is for plan terms ({@L +!T : C <- B}); lowering refuses it
// elsewhere.
auto const plan_label_def = mark >>
                            (lit('@') >
                             (variable[actions::assign] | literal[actions::assign] |
                              list[actions::make_unnamed_label] | expected("a plan label")));
auto const trigger_def = mark >> ((x3::char_('^')[actions::set_trigger_op] >
                                   goal_state_type[actions::set_trigger_type] >
                                   goal_literal[actions::set_trigger_literal]) |
                                  (x3::char_("+-")[actions::set_trigger_op] >>
                                   -x3::char_("!?")[actions::set_trigger_type] >
                                   goal_literal[actions::set_trigger_literal]));
auto const goal_state_type_def = x3::char_("!?");
auto const plan_parts =
    mark >>
    -(&lit('@') >> plan_label[actions::set_label]) >> trigger[actions::set_trigger] >> code_mark >>
    -(lit(':') > term[actions::set_context]) >> -(lit("<:") > term[actions::set_goal_condition]) >>
    -(lit("<-") > body[actions::set_body]);
// Sub-plans: `{` plans `}` right after the plan's '.', told from a directive (`{ include(..) }`,
// `{ begin .. }`) by what follows the brace, as Jason's LOOKAHEAD does.
auto const subplans = &(lit('{') >> (x3::char_("@+^-") | '}')) >> lit('{') >>
                      *(&x3::char_("@+^-") >> plan[actions::push_subplan]) > '}';
auto const plan_def = (plan_parts > plan_end) >> -subplans;
auto const clause_def = goal_literal >> -(lit(":-") > term) > clause_end;
auto const initial_goal_def = mark >> (lit('!') > goal_literal[actions::set_goal] > clause_end);
auto const directive_def = mark >>
                           (lit('{') >
                            ((kw("begin")[actions::set_begin] > literal[actions::set_directive]) |
                             kw("end")[actions::set_end] | literal[actions::set_directive] |
                             expected("a directive")) > '}');
auto const end_of_agent_def = x3::eoi;
auto const end_of_text_def = x3::eoi;
auto const agent_rule_def = *((&lit('{') >> directive[actions::push_component]) |
                              (&lit('!') >> initial_goal[actions::push_component]) |
                              (&x3::char_("@+^-") >> plan[actions::push_component]) |
                              clause[actions::push_component]) > end_of_agent;
auto const term_rule_def = term > end_of_text;
auto const plan_rule_def = plan_parts >> -clause_end > end_of_text;

BOOST_SPIRIT_DEFINE(functor_name, var_name, string_body, number, string_lit, term, term_items,
                    arith, arith_items, unary, signed_primary, primary, binop, arith_op, args,
                    literal, variable, negated_variable, goal_literal, list, list_tail, plan_term,
                    clause_end, plan_end, step_end, body_end, body, block, cond_block, body_formula,
                    group, fork_and, fork_or, statement, body_element, plan_label, trigger,
                    goal_state_type, plan, clause, initial_goal, directive, end_of_agent,
                    end_of_text, agent_rule, term_rule, plan_rule)

}  // namespace teamd::syntax::parser
