// The fake NXT's table: its size, the coloured sheets (injured people), obstacles. Read from
// a small text format (docs/robots.md "Arena files"); the default is the thesis's table with
// four sheets. Plain values.
//
//   # sizes in cm; origin bottom-left, x right, y up
//   arena 200 240
//   sheet 100 26 Red            # centre x y, colour (Light_gray for "Light gray") [w h]
//   obstacle 80 199 92 214      # x0 y0 x1 y1
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "wire/result.h"

namespace teamd::nxt {

struct Sheet {
  double x = 0, y = 0;        // centre
  double w = 21.0, h = 29.7;  // A4
  std::string colour;
  bool contains(double px, double py) const {
    return px >= x - w / 2 && px <= x + w / 2 && py >= y - h / 2 && py <= y + h / 2;
  }
};

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct Arena {
  double width = 200, height = 240;
  std::vector<Sheet> sheets;
  std::vector<Box> obstacles;
};

// The thesis table (x 0..200, y 0..240 holds the 2012 code's coordinates x 20..170,
// y 20..220): 2 Red, 1 Navy, 1 Green sheet along the rescuer's tour, one box of rubble.
Arena default_arena();

// Errors name the line: "arena.txt:3: ...".
Result<Arena> parse_arena(std::string_view text, std::string_view source_name = "arena");
// Reads at most max_arena_file_bytes (a larger file, or /dev/zero, is an error).
inline constexpr std::size_t max_arena_file_bytes = 1 << 20;
Result<Arena> load_arena(const std::string& path);
std::string format_arena(const Arena& arena);

}  // namespace teamd::nxt
