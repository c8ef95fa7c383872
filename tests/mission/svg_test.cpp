// `fake-nxt --svg FILE` and `teamd --fake-nxt --svg FILE` after a real rescue mission: the file
// is well-formed XML with an <svg> root, the table, the four sheets (faded: the operator took
// each away after its discharge), and each robot's track starting at its start pose and
// staying on the table.
#include <cctype>
#include <cmath>
#include <set>

#include "mission_run.h"

namespace teamd::mission_testing {
namespace {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // the character data directly inside (for <title> and <text>)
};

// A small XML reader, enough to prove well-formedness of what svg.cpp writes: balanced tags,
// quoted attributes, no stray '<' or '&' in text. Returns every element in document order, or
// an error message.
struct Parsed {
  std::vector<Element> elements;
  std::string error;
};

Parsed parse_xml(const std::string& doc) {
  Parsed p;
  std::vector<std::size_t> open;  // indices into elements
  std::size_t i = 0;
  const auto fail = [&](const std::string& why) {
    p.error = why + " at byte " + std::to_string(i);
    return p;
  };
  const auto check_text = [&](const std::string& t) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '<') return false;
      if (t[k] == '&') {
        const auto semi = t.find(';', k);
        if (semi == std::string::npos) return false;
        const std::string ent = t.substr(k, semi - k + 1);
        if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
          return false;
      }
    }
    return true;
  };
  bool root_seen = false;
  while (i < doc.size()) {
    if (doc[i] != '<') {
      const auto next = doc.find('<', i);
      const std::string t = doc.substr(i, next == std::string::npos ? std::string::npos : next - i);
      if (!check_text(t)) return fail("bad character data");
      if (open.empty() && t.find_first_not_of(" \t\r\n") != std::string::npos)
        return fail("text outside the root");
      if (!open.empty()) p.elements[open.back()].text += t;
      if (next == std::string::npos) break;
      i = next;
      continue;
    }
    const auto close = doc.find('>', i);
    if (close == std::string::npos) return fail("unterminated tag");
    std::string tag = doc.substr(i + 1, close - i - 1);
    i = close + 1;
    if (tag.starts_with("?") || tag.starts_with("!--")) continue;
    if (tag.starts_with("/")) {
      if (open.empty() || p.elements[open.back()].name != tag.substr(1))
        return fail("mismatched </" + tag.substr(1) + ">");
      open.pop_back();
      continue;
    }
    const bool empty = tag.ends_with("/");
    if (empty) tag.pop_back();
    if (open.empty() && root_seen) return fail("a second root element");
    Element e;
    std::size_t k = 0;
    while (k < tag.size() && !std::isspace(static_cast<unsigned char>(tag[k]))) e.name += tag[k++];
    if (e.name.empty()) return fail("empty tag name");
    while (k < tag.size()) {
      while (k < tag.size() && std::isspace(static_cast<unsigned char>(tag[k]))) ++k;
      if (k == tag.size()) break;
      const auto eq = tag.find('=', k);
      if (eq == std::string::npos || eq + 1 >= tag.size() || tag[eq + 1] != '"')
        return fail("unquoted attribute in <" + e.name + ">");
      const auto end = tag.find('"', eq + 2);
      if (end == std::string::npos) return fail("unterminated attribute");
      const std::string value = tag.substr(eq + 2, end - eq - 2);
      if (!check_text(value)) return fail("bad attribute value");
      e.attributes[tag.substr(k, eq - k)] = value;
      k = end + 1;
    }
    root_seen = true;
    p.elements.push_back(std::move(e));
    if (!empty) open.push_back(p.elements.size() - 1);
  }
  if (!open.empty()) {
    p.error = "unclosed <" + p.elements[open.back()].name + ">";
  }
  if (!root_seen) p.error = "no element";
  return p;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Points of a polyline in table cm (svg.cpp: 1 cm = 3 px, y flipped, table height h cm).
std::vector<std::pair<double, double>> track_cm(const Element& polyline, double table_height_cm) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(polyline.attributes.at("points"));
  for (std::string xy; in >> xy;) {
    const auto comma = xy.find(',');
    out.emplace_back(std::stod(xy.substr(0, comma)) / 3,
                     table_height_cm - std::stod(xy.substr(comma + 1)) / 3);
  }
  return out;
}

// The checks both pictures share; returns the tracks (by <title>).
std::map<std::string, std::vector<std::pair<double, double>>> check_picture(
    const std::string& svg) {
  std::map<std::string, std::vector<std::pair<double, double>>> tracks;
  Parsed p = parse_xml(svg);
  EXPECT_EQ(p.error, "") << svg.substr(0, 2000);
  if (!p.error.empty() || p.elements.empty()) return tracks;
  EXPECT_EQ(p.elements[0].name, "svg");
  EXPECT_EQ(p.elements[0].attributes["xmlns"], "http://www.w3.org/2000/svg");
  int sheets = 0, faded = 0;
  std::set<std::string> fills;
  for (std::size_t i = 0; i < p.elements.size(); ++i) {
    const Element& e = p.elements[i];
    if (e.name == "rect" && i + 1 < p.elements.size() && p.elements[i + 1].name == "title") {
      ++sheets;  // sheets carry a <title> with their colour
      fills.insert(e.attributes.at("fill"));
      faded += e.attributes.at("opacity") == "0.25" &&
               p.elements[i + 1].text.find("(removed)") != std::string::npos;
    }
    if (e.name == "polyline" && i + 1 < p.elements.size() && p.elements[i + 1].name == "title") {
      tracks[p.elements[i + 1].text] = track_cm(e, 240);
    }
  }
  EXPECT_EQ(sheets, 4) << svg;
  EXPECT_EQ(faded, 4) << "every discharged patient's sheet is faded\n" << svg;
  EXPECT_EQ(fills, (std::set<std::string>{"red", "#8b1c8b", "green"})) << svg;
  for (const auto& [name, points] : tracks) {
    EXPECT_GT(points.size(), 50u) << name;  // a point every 100 mission ms
    for (const auto& [x, y] : points) {
      EXPECT_TRUE(x >= 0 && x <= 200 && y >= 0 && y <= 240)
          << name << " off the table at " << x << "," << y;
      if (!(x >= 0 && x <= 200 && y >= 0 && y <= 240)) break;
    }
  }
  return tracks;
}

double distance(std::pair<double, double> a, std::pair<double, double> b) {
  return std::hypot(a.first - b.first, a.second - b.second);
}

TEST(FakeNxtSvg, AFakeNxtProcessPicturesItsRobotsPathAndTheSheets) {
  TempDir dir("svg");
  const std::string svg = dir.file("rescuer.svg");
  Lab lab(1, "teamd", "", svg);
  ASSERT_TRUE(lab.start());
  auto teamd = start_teamd({"--seed", "1", write_project(dir, lab)});
  Mission m = finish(*teamd);
  lab.stop();  // SIGTERM: the picture is written at exit
  ASSERT_EQ(m.status, 0) << m.out << m.err;
  const std::string picture = read_text(svg);
  ASSERT_FALSE(picture.empty()) << "no " << svg;
  auto tracks = check_picture(picture);
  ASSERT_TRUE(tracks.count("true track")) << picture.substr(0, 2000);
  const auto& t = tracks["true track"];
  EXPECT_LT(distance(t.front(), {20, 20}), 3) << "the rescuer starts at (20, 20)";
  // The tour reaches its far corners (170, 30) and (170, 210).
  double near_first = 1e9, near_second = 1e9;
  for (const auto& p : t) {
    near_first = std::min(near_first, distance(p, {170, 30}));
    near_second = std::min(near_second, distance(p, {170, 210}));
  }
  EXPECT_LT(near_first, 5);
  EXPECT_LT(near_second, 5);
  EXPECT_NE(picture.find("Rescuer (rescuer, teamd)"), std::string::npos);
}

TEST(FakeNxtSvg, TeamdFakeNxtPicturesEveryRobotOnOneTable) {
  TempDir dir("svg-team");
  const std::string svg = dir.file("run.svg");
  auto teamd = start_teamd({"--fake-nxt", "--seed", "1", "--svg", svg,
                            std::string(TEAMD_SOURCE_DIR) + "/agents/rescue.mas2j"});
  Mission m = finish(*teamd);
  ASSERT_EQ(m.status, 0) << m.out << m.err;
  auto tracks = check_picture(read_text(svg));
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_LT(distance(tracks["Rescuer (track)"].front(), {20, 20}), 3);
  EXPECT_LT(distance(tracks["Doctor1 (track)"].front(), {20, 100}), 3);
  EXPECT_LT(distance(tracks["Doctor2 (track)"].front(), {20, 200}), 3);
  // Each patient was visited by a doctor: some doctor's track passes over every sheet.
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{100, 26}, {170, 120}, {140, 207}, {120, 168}}) {
    double nearest = 1e9;
    for (const char* d : {"Doctor1 (track)", "Doctor2 (track)"})
      for (const auto& p : tracks[d]) nearest = std::min(nearest, distance(p, {x, y}));
    EXPECT_LT(nearest, 15) << "no doctor near the sheet at " << x << "," << y;
  }
}

}  // namespace
}  // namespace teamd::mission_testing
