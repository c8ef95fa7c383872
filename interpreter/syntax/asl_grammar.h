// The AgentSpeak grammar's X3 rules, declared for instantiation in asl_grammar.cpp
// (Boost's rexpr layout). Only grammar translation units include this header.
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "syntax/ast.h"
#include "syntax/config.h"

namespace teamd::syntax::parser {

struct agent_class;
struct term_entry_class;
struct plan_entry_class;
using agent_type = x3::rule<agent_class, ast::Agent>;
using term_entry_type = x3::rule<term_entry_class, ast::Node>;
using plan_entry_type = x3::rule<plan_entry_class, ast::Plan>;

BOOST_SPIRIT_DECLARE(agent_type, term_entry_type, plan_entry_type)

const agent_type& agent_grammar();
const term_entry_type& term_grammar();
const plan_entry_type& plan_grammar();

}  // namespace teamd::syntax::parser
