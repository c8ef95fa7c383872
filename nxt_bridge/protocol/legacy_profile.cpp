// Legacy (2012) strings.
#include "protocol/legacy_profile.h"

#include <cmath>
#include <vector>

#include "protocol/text_fields.h"

namespace teamd::nxt {
std::string format_legacy_target(const LegacyTarget& t) {
  return std::to_string(t.key) + ";" + format_decimal(t.x) + ";" + format_decimal(t.y) + ";" +
         (t.colour.empty() ? std::string("Red") : t.colour);
}

Result<LegacyTarget> parse_legacy_target(std::string_view text) {
  std::vector<std::string_view> f;
  for (std::size_t start = 0;;) {
    const auto semi = text.find(';', start);
    f.push_back(text.substr(start, semi == std::string_view::npos ? semi : semi - start));
    if (semi == std::string_view::npos) break;
    start = semi + 1;
  }
  if (f.size() != 4) {
    return make_error(ErrorKind::unknown_message, "'" + std::string(text) + "'",
                      std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  auto key = parse_unsigned(f[0], 1'000'000);
  auto x = parse_decimal(f[1]), y = parse_decimal(f[2]);
  if (!key || *key == 0 || !x || !y) return malformed_message(text, "K;X;Y;Colour needs numbers");
  if (!is_lejos_colour(f[3])) return malformed_message(text, "unknown colour name");
  return LegacyTarget{static_cast<int>(*key), *x, *y, std::string(f[3])};
}

Result<RobotMessage> parse_legacy_robot_message(std::string_view text) {
  if (text == legacy_end) return RobotMessage{SearchEnd{}};
  if (text == legacy_done) return RobotMessage{LegacyDone{}};
  auto t = parse_legacy_target(text);
  if (!t) return t.error();
  return RobotMessage{Found{t->key, t->x, t->y, t->colour}};
}

std::string format_legacy_found(const Found& f) {
  return std::to_string(f.key) + ";" + std::to_string(std::lround(f.x)) + ";" +
         std::to_string(std::lround(f.y)) + ";" + f.colour;
}

}  // namespace teamd::nxt
