// Arena text format.
#include "fake/arena_layout.h"

#include <fstream>
#include <sstream>

#include "protocol/text_fields.h"

namespace teamd::nxt {

Arena default_arena() {
  Arena a;
  a.sheets = {
      {100, 26, 21, 29.7, "Red"},     // leg 1: (20,20) -> (170,30)
      {170, 120, 21, 29.7, "Navy"},   // leg 2: (170,30) -> (170,210)
      {140, 207, 21, 29.7, "Red"},    // leg 3: (170,210) -> (50,200)
      {120, 168, 21, 29.7, "Green"},  // leg 4: (50,200) -> (160,150)
  };
  a.obstacles = {{80, 199, 92, 214}};  // rubble across leg 3: the tour must go round and resume
  return a;
}

Result<Arena> parse_arena(std::string_view text, std::string_view source) {
  Arena a;
  a.sheets.clear();
  a.obstacles.clear();
  std::istringstream in{std::string(text)};
  std::string line;
  int line_no = 0;
  bool sized = false;
  const auto fail = [&](const std::string& why) {
    return make_error(ErrorKind::malformed_message,
                      std::string(source) + ":" + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    if (w.empty()) continue;
    std::vector<double> n;
    for (std::size_t i = 1; i < w.size(); ++i) {
      if (w[0] == "sheet" && i == 3) continue;  // the colour
      auto v = parse_decimal(w[i]);
      if (!v) return fail("'" + w[i] + "' is not a number");
      n.push_back(*v);
    }
    if (w[0] == "arena") {
      if (n.size() != 2 || n[0] <= 0 || n[1] <= 0) return fail("arena WIDTH HEIGHT");
      a.width = n[0];
      a.height = n[1];
      sized = true;
    } else if (w[0] == "sheet") {
      if (w.size() != 4 && w.size() != 6) return fail("sheet X Y COLOUR [W H]");
      Sheet s{n[0], n[1], 21, 29.7, w[3]};
      for (auto& c : s.colour) {
        if (c == '_') c = ' ';
      }
      if (!is_lejos_colour(s.colour)) return fail("unknown colour '" + w[3] + "'");
      if (w.size() == 6) {
        s.w = n[2];
        s.h = n[3];
      }
      a.sheets.push_back(s);
    } else if (w[0] == "obstacle") {
      if (n.size() != 4 || n[0] >= n[2] || n[1] >= n[3])
        return fail("obstacle X0 Y0 X1 Y1 (X0 < X1, Y0 < Y1)");
      a.obstacles.push_back({n[0], n[1], n[2], n[3]});
    } else {
      return fail("unknown keyword '" + w[0] + "' (arena, sheet, obstacle)");
    }
  }
  if (!sized) return fail("missing 'arena WIDTH HEIGHT'");
  return a;
}

Result<Arena> load_arena(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return make_error(ErrorKind::io, "cannot read arena file " + path);
  // Bounded: an arena is a few lines (`--arena /dev/zero` read without end).
  std::string text(max_arena_file_bytes + 1, '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.size() > max_arena_file_bytes) {
    return make_error(ErrorKind::io, "arena file " + path + " is larger than " +
                                         std::to_string(max_arena_file_bytes) + " bytes");
  }
  return parse_arena(text, path);
}

std::string format_arena(const Arena& a) {
  std::string out = "arena " + format_decimal(a.width) + " " + format_decimal(a.height) + "\n";
  for (const auto& s : a.sheets) {
    std::string colour = s.colour;
    for (auto& c : colour) {
      if (c == ' ') c = '_';
    }
    out += "sheet " + format_decimal(s.x) + " " + format_decimal(s.y) + " " + colour + " " +
           format_decimal(s.w) + " " + format_decimal(s.h) + "\n";
  }
  for (const auto& b : a.obstacles) {
    out += "obstacle " + format_decimal(b.x0) + " " + format_decimal(b.y0) + " " +
           format_decimal(b.x1) + " " + format_decimal(b.y1) + "\n";
  }
  return out;
}

}  // namespace teamd::nxt
