// The interpreter's view of terms: the public Term (<teamd/term.h>), the layout of its
// nodes under their short names (term.cpp, collection.h build them), and what the
// operators of expressions are.
#pragma once

#include <teamd/term.h>

#include <string_view>

#include "terms/atom.h"

namespace teamd {

using detail::ConsNode;
using detail::ExprNode;
using detail::Node;
using detail::StringNode;
using detail::StructNode;

bool is_arithmetic(Op op);
bool is_relational(Op op);
bool is_logical(Op op);
std::string_view op_text(Op op);

}  // namespace teamd
