// Boost.Fusion adaptations of the AST structs whose rules fill them by X3's automatic
// attribute propagation (`%=`); the others are built in semantic actions.
#pragma once

#include <boost/fusion/include/adapt_struct.hpp>

#include "syntax/ast.h"

BOOST_FUSION_ADAPT_STRUCT(teamd::syntax::ast::Clause, head, body)
BOOST_FUSION_ADAPT_STRUCT(teamd::syntax::ast::MasOption, key, value)
