// SVG output: 1 cm = 3 px, y flipped so the arena's origin is bottom-left as in the thesis.
#include "fake/svg.h"

#include <cstdio>

namespace teamd::nxt {
namespace {

constexpr double scale = 3.0;

std::string fill_for(const std::string& colour) {
  if (colour == "Navy") return "#8b1c8b";  // LeJOS "Navy" is really magenta
  if (colour == "Light gray") return "#cccccc";
  if (colour == "Dark Gray") return "#555555";
  std::string lower;
  for (char c : colour) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower;
}

// Names and titles come from the command line and the .mas2j: escaped, so the file stays XML.
std::string text(const std::string& raw) {
  std::string out;
  for (char c : raw) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svg_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The picture's frame, the table, its obstacles and sheets (faded once `removed(i)`), in
// table coordinates flipped so that y grows upwards.
struct Canvas {
  double h;
  std::string X(double x) const { return svg_number(x * scale); }
  std::string Y(double y) const { return svg_number(h - y * scale); }
};

template <class Removed>
std::string svg_table(const Arena& a, const std::string& title, const Canvas& c, Removed removed) {
  const double w = a.width * scale, h = c.h;
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(w + 20) +
                    "\" height=\"" + svg_number(h + 40) + "\" viewBox=\"-10 -30 " +
                    svg_number(w + 20) + " " + svg_number(h + 40) + "\">\n";
  out += "<text x=\"0\" y=\"-10\" font-family=\"sans-serif\" font-size=\"14\">" + text(title) +
         "</text>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + svg_number(w) + "\" height=\"" + svg_number(h) +
         "\" fill=\"#f4f1e8\" stroke=\"black\" stroke-width=\"2\"/>\n";
  for (const auto& b : a.obstacles) {
    out += "<rect x=\"" + c.X(b.x0) + "\" y=\"" + c.Y(b.y1) + "\" width=\"" +
           svg_number((b.x1 - b.x0) * scale) + "\" height=\"" + svg_number((b.y1 - b.y0) * scale) +
           "\" fill=\"#777\"/>\n";
  }
  for (std::size_t i = 0; i < a.sheets.size(); ++i) {
    const auto& s = a.sheets[i];
    const bool gone = removed(i);
    out += "<rect x=\"" + c.X(s.x - s.w / 2) + "\" y=\"" + c.Y(s.y + s.h / 2) + "\" width=\"" +
           svg_number(s.w * scale) + "\" height=\"" + svg_number(s.h * scale) + "\" fill=\"" +
           fill_for(s.colour) + "\" opacity=\"" + (gone ? "0.25" : "0.9") + "\"><title>" +
           text(s.colour) + (gone ? " (removed)" : "") + "</title></rect>\n";
  }
  return out;
}

}  // namespace

std::string render_team_svg(const std::vector<std::pair<std::string, World>>& robots,
                            const std::string& title) {
  if (robots.empty()) return render_svg(World(default_arena(), RobotPose{}, 1), title);
  static const char* colours[] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#16a085"};
  const Arena& a = robots.front().second.arena();
  const Canvas c{a.height * scale};
  const auto X = [&](double x) { return c.X(x); };
  const auto Y = [&](double y) { return c.Y(y); };
  std::string out = svg_table(a, title, c, [&](std::size_t i) {
    for (const auto& robot : robots) {
      const World& world = robot.second;
      if (i < world.arena().sheets.size() && world.removed(i)) return true;
    }
    return false;
  });
  std::size_t k = 0;
  for (const auto& [name, world] : robots) {
    const char* colour = colours[k++ % (sizeof colours / sizeof *colours)];
    std::string points;
    for (const auto& p : world.track()) points += X(p.x) + "," + Y(p.y) + " ";
    out += "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"2\"><title>" + text(name) + " (track)</title></polyline>\n";
    const auto& t = world.truth();
    out += "<circle cx=\"" + X(t.x) + "\" cy=\"" + Y(t.y) + "\" r=\"" +
           svg_number(World::body_radius * scale) + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"2\"><title>" + text(name) + "</title></circle>\n";
    out += "<text x=\"" + X(t.x + World::body_radius + 2) + "\" y=\"" + Y(t.y) +
           "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"" + colour + "\">" + text(name) +
           "</text>\n";
  }
  out += "</svg>\n";
  return out;
}

std::string render_svg(const World& world, const std::string& title) {
  const Canvas c{world.arena().height * scale};
  const auto X = [&](double x) { return c.X(x); };
  const auto Y = [&](double y) { return c.Y(y); };
  std::string out =
      svg_table(world.arena(), title, c, [&](std::size_t i) { return world.removed(i); });
  std::string points;
  for (const auto& p : world.track()) points += X(p.x) + "," + Y(p.y) + " ";
  out += "<polyline points=\"" + points +
         "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"2\"><title>true "
         "track</title></polyline>\n";
  const auto& t = world.truth();
  const auto& o = world.odometry();
  out +=
      "<circle cx=\"" + X(t.x) + "\" cy=\"" + Y(t.y) + "\" r=\"" +
      svg_number(World::body_radius * scale) +
      "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"2\"><title>true pose</title></circle>\n";
  out += "<circle cx=\"" + X(o.x) + "\" cy=\"" + Y(o.y) +
         "\" r=\"4\" fill=\"#e07b00\"><title>odometry</title></circle>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace teamd::nxt
