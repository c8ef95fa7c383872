// The arithmetic functions of Jason's standard library (math.abs, .length, ...), known
// to the parser, which turns a call of one into an expression evaluated by arith.h.
#pragma once

#include <cstddef>
#include <string_view>

namespace teamd {

// True when `name` with `arity` arguments is an arithmetic function
// (e.g. "math.max"/2 or /1 on a list, ".length"/1, "math.random"/0 or /1, "system.time"/0).
bool is_arithmetic_function(std::string_view name, std::size_t arity);

}  // namespace teamd
