// The table of Jason's arithmetic function names and arities.
#include "logic/arith_functions.h"

#include <array>
#include <utility>

namespace teamd {

bool is_arithmetic_function(std::string_view name, std::size_t arity) {
  // Jason 3.3's jason.functions (FunctionRegister and .count), plus math.pow and math.exp.
  static constexpr std::array<std::pair<std::string_view, int>, 30> table{{
      {"math.abs", 1},    {"math.max", 2},     {"math.min", 2},  {"math.sqrt", 1},
      {"math.max", 1},    {"math.min", 1},     {"math.mean", 1}, {"system.time", 0},
      {"math.round", 1},  {"math.floor", 1},   {"math.ceil", 1}, {"math.random", 0},
      {"math.random", 1}, {"math.log", 1},     {"math.sum", 1},  {"math.average", 1},
      {"math.median", 1}, {"math.std_dev", 1}, {"math.e", 0},    {"math.pi", 0},
      {"math.sin", 1},    {"math.cos", 1},     {"math.tan", 1},  {"math.asin", 1},
      {"math.acos", 1},   {"math.atan", 1},    {".length", 1},   {".count", 1},
      {"math.pow", 2},    {"math.exp", 1},
  }};
  for (const auto& [n, a] : table)
    if (n == name && static_cast<std::size_t>(a) == arity) return true;
  return false;
}

}  // namespace teamd
