// The .mas2j project grammar's X3 rule, declared for instantiation in mas2j_grammar.cpp.
// Only grammar translation units include this header.
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "syntax/ast.h"
#include "syntax/config.h"

namespace teamd::syntax::parser {

struct mas_class;
using mas_type = x3::rule<mas_class, ast::Mas>;

BOOST_SPIRIT_DECLARE(mas_type)

const mas_type& mas_grammar();

}  // namespace teamd::syntax::parser
