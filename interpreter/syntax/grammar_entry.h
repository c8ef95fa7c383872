// Plain entry points into the X3 grammars (implemented in asl_grammar.cpp and
// mas2j_grammar.cpp) so that lowering and the public API never include Spirit.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "syntax/ast.h"
#include "syntax/node_arena.h"

namespace teamd::syntax {

// The first syntax error of a text: byte offset and a message for humans.
struct SyntaxError {
  std::uint32_t offset = 0;
  std::string message;
};

// The tree's nodes go into `arena` and view `text`: both must outlive `out`.
// `max_depth` bounds the height of term trees (operator chains nest without brackets).
// With a `sink`, components are handed to it as they are parsed instead of stored, and
// the arena is reset after each (a sink must not keep the component).
bool parse_agent_syntax(std::string_view text, Arena& arena, ast::Agent& out, SyntaxError& error,
                        std::uint32_t max_depth,
                        const std::function<void(ast::Component&&)>* sink = nullptr);
// A term or logical formula (Jason's log_expr), then the end of the text.
bool parse_term_syntax(std::string_view text, Arena& arena, ast::Node& out, SyntaxError& error,
                       std::uint32_t max_depth);
// A plan or a trigger alone, with an optional final '.'.
bool parse_plan_syntax(std::string_view text, Arena& arena, ast::Plan& out, SyntaxError& error,
                       std::uint32_t max_depth);
bool parse_mas_syntax(std::string_view text, Arena& arena, ast::Mas& out, SyntaxError& error);

}  // namespace teamd::syntax
