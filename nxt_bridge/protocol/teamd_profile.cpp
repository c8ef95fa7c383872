// teamd profile: `VERB field field ...`, fields as in docs/nxt-protocol.md.
#include "protocol/teamd_profile.h"

#include <vector>

#include "protocol/text_fields.h"

namespace teamd::nxt {
namespace {

std::vector<std::uint8_t> bytes_of(std::string_view text) {
  return std::vector<std::uint8_t>(text.begin(), text.end());
}
Error unknown(std::string_view text) {
  return make_error(ErrorKind::unknown_message, "'" + std::string(text) + "'", bytes_of(text));
}

// A free-text tail (reason, colour, error text): printable ASCII, as the robots' own strings.
bool printable(std::string_view t) {
  for (char c : t) {
    if (c < 0x20 || c > 0x7E) return false;
  }
  return true;
}

std::string verb_of(std::string_view text) { return std::string(text.substr(0, text.find(' '))); }

std::string format_command(const PcCommand& c) {
  std::string out = "CMD " + std::to_string(c.id) + " ";
  const Command& k = c.command;
  switch (k.kind) {
    case CommandKind::go_to:
      return out + "GOTO " + format_decimal(k.x) + " " + format_decimal(k.y);
    case CommandKind::stop:
      return out + "STOP";
    case CommandKind::beep:
      return out + "BEEP";
    case CommandKind::attend:
      return out + "ATTEND " + std::to_string(k.ms);
    case CommandKind::start_search:
      return out + "SEARCH_START";
    case CommandKind::stop_search:
      return out + "SEARCH_STOP";
    case CommandKind::remove_sheet:
      return out + "REMOVE " + std::to_string(k.key);
  }
  return out;
}

Result<PcMessage> parse_command(std::string_view text, const std::vector<std::string_view>& t) {
  // CMD id VERB args...
  if (t.size() < 3) return malformed_message(text, "CMD needs an id and a verb");
  auto id = parse_unsigned(t[1]);
  if (!id) return malformed_message(text, "bad command id");
  PcCommand c{static_cast<CommandId>(*id), {}};
  const auto verb = t[2];
  const auto argc = t.size() - 3;
  const auto want = [&](std::size_t n) { return argc == n; };
  if (verb == "GOTO" && want(2)) {
    auto x = parse_decimal(t[3]), y = parse_decimal(t[4]);
    if (!x || !y) return malformed_message(text, "GOTO needs two decimals");
    c.command = Command::go_to(*x, *y);
  } else if (verb == "STOP" && want(0)) {
    c.command = Command::simple(CommandKind::stop);
  } else if (verb == "BEEP" && want(0)) {
    c.command = Command::simple(CommandKind::beep);
  } else if (verb == "ATTEND" && want(1)) {
    auto ms = parse_unsigned(t[3], 86'400'000);
    if (!ms) return malformed_message(text, "ATTEND needs milliseconds (0..86400000)");
    c.command = Command::attend(static_cast<std::int64_t>(*ms));
  } else if (verb == "SEARCH_START" && want(0)) {
    c.command = Command::simple(CommandKind::start_search);
  } else if (verb == "SEARCH_STOP" && want(0)) {
    c.command = Command::simple(CommandKind::stop_search);
  } else if (verb == "REMOVE" && want(1)) {
    auto key = parse_unsigned(t[3], 1'000'000);
    if (!key) return malformed_message(text, "REMOVE needs a sheet key");
    c.command = Command::remove_sheet(static_cast<int>(*key));
  } else {
    return malformed_message(text, "unknown command or wrong number of fields");
  }
  return PcMessage{c};
}

template <class T>
Result<T> parse_counter(std::string_view text, const std::vector<std::string_view>& t) {
  if (t.size() != 2) return malformed_message(text, "needs one number");
  auto n = parse_unsigned(t[1]);
  if (!n) return malformed_message(text, "bad number");
  return T{static_cast<std::uint32_t>(*n)};
}

}  // namespace

std::string format_pc_message(const PcMessage& m) {
  if (auto* h = std::get_if<PcHello>(&m))
    return "HELLO " + h->session + " " + std::to_string(h->version);
  if (auto* c = std::get_if<PcCommand>(&m)) return format_command(*c);
  if (auto* p = std::get_if<Ping>(&m)) return "PING " + std::to_string(p->n);
  if (std::holds_alternative<PcHalt>(m)) return "HALT";
  return "PONG " + std::to_string(std::get<Pong>(m).n);
}

Result<PcMessage> parse_pc_message(std::string_view text) {
  if (text.empty()) return unknown(text);
  if (!printable(text)) return malformed_message(text, "non-printable character");
  const auto verb = verb_of(text);
  const std::size_t max_tokens = 0;
  auto t = split_tokens(text, max_tokens);
  if (verb == "HELLO") {
    if (!t || t->size() != 3) return malformed_message(text, "HELLO session version");
    auto v = parse_unsigned((*t)[2], 1000);
    if (!v || (*t)[1].size() > 32) return malformed_message(text, "bad HELLO fields");
    return PcMessage{PcHello{std::string((*t)[1]), static_cast<int>(*v)}};
  }
  if (verb == "CMD") {
    if (!t) return malformed_message(text, "empty field");
    return parse_command(text, *t);
  }
  if (verb == "HALT") {
    if (!t || t->size() != 1) return malformed_message(text, "HALT has no fields");
    return PcMessage{PcHalt{}};
  }
  if (verb == "PING" || verb == "PONG") {
    if (!t) return malformed_message(text, "empty field");
    if (verb == "PING") {
      auto p = parse_counter<Ping>(text, *t);
      if (!p) return p.error();
      return PcMessage{*p};
    }
    auto p = parse_counter<Pong>(text, *t);
    if (!p) return p.error();
    return PcMessage{*p};
  }
  return unknown(text);
}

std::string format_robot_message(const RobotMessage& m) {
  struct Visitor {
    std::string operator()(const Hello& h) const {
      return "HELLO " + h.name + " " + h.role + " " + std::to_string(h.version) + " " +
             std::to_string(h.boot);
    }
    std::string operator()(const Ack& a) const { return "ACK " + std::to_string(a.id); }
    std::string operator()(const Done& d) const { return "DONE " + std::to_string(d.id); }
    std::string operator()(const Fail& f) const {
      return "FAIL " + std::to_string(f.id) + " " + (f.reason.empty() ? "failed" : f.reason);
    }
    std::string operator()(const Found& f) const {
      return "FOUND " + std::to_string(f.key) + " " + format_decimal(f.x) + " " +
             format_decimal(f.y) + " " + f.colour;
    }
    std::string operator()(const Pose& p) const {
      return "POSE " + format_decimal(p.x) + " " + format_decimal(p.y) + " " +
             format_decimal(p.heading);
    }
    std::string operator()(const Obstacle& o) const {
      return "OBSTACLE " + format_decimal(o.distance_cm);
    }
    std::string operator()(const Bump&) const { return "BUMP"; }
    std::string operator()(const Battery& b) const {
      return "BATTERY " + std::to_string(b.millivolts);
    }
    std::string operator()(const SearchEnd&) const { return "SEARCH_END"; }
    std::string operator()(const Ping& p) const { return "PING " + std::to_string(p.n); }
    std::string operator()(const Pong& p) const { return "PONG " + std::to_string(p.n); }
    std::string operator()(const RobotError& e) const { return "ERR " + e.text; }
    std::string operator()(const LegacyDone&) const { return "done"; }
  };
  return std::visit(Visitor{}, m);
}

Result<RobotMessage> parse_robot_message(std::string_view text) {
  if (text.empty()) return unknown(text);
  if (!printable(text)) return malformed_message(text, "non-printable character");
  const auto verb = verb_of(text);
  // Verbs whose last field is free text keep their spaces.
  std::size_t max_tokens = 0;
  if (verb == "FAIL") max_tokens = 3;
  if (verb == "FOUND") max_tokens = 5;
  if (verb == "ERR") max_tokens = 2;
  auto t = split_tokens(text, max_tokens);
  if (!t) return malformed_message(text, "empty field (double or trailing space)");
  const auto& f = *t;
  const auto n = f.size();
  const auto id = [&](std::size_t i) { return parse_unsigned(f[i]); };
  if (verb == "HELLO") {
    if (n != 5) return malformed_message(text, "HELLO name role version boot");
    auto v = parse_unsigned(f[3], 1000);
    auto boot = parse_unsigned(f[4]);
    if (!v || !boot) return malformed_message(text, "bad HELLO numbers");
    return RobotMessage{Hello{std::string(f[1]), std::string(f[2]), static_cast<int>(*v),
                              static_cast<std::uint32_t>(*boot)}};
  }
  if (verb == "ACK" || verb == "DONE") {
    if (n != 2 || !id(1)) return malformed_message(text, "needs one command id");
    const auto i = static_cast<CommandId>(*id(1));
    return verb == "ACK" ? RobotMessage{Ack{i}} : RobotMessage{Done{i}};
  }
  if (verb == "FAIL") {
    if (n != 3 || !id(1)) return malformed_message(text, "FAIL id reason");
    return RobotMessage{Fail{static_cast<CommandId>(*id(1)), std::string(f[2])}};
  }
  if (verb == "FOUND") {
    if (n != 5) return malformed_message(text, "FOUND key x y colour");
    auto key = parse_unsigned(f[1], 1'000'000);
    auto x = parse_decimal(f[2]), y = parse_decimal(f[3]);
    if (!key || *key == 0 || !x || !y) return malformed_message(text, "bad FOUND numbers");
    if (!is_lejos_colour(f[4])) return malformed_message(text, "unknown colour name");
    return RobotMessage{Found{static_cast<int>(*key), *x, *y, std::string(f[4])}};
  }
  if (verb == "POSE") {
    if (n != 4) return malformed_message(text, "POSE x y heading");
    auto x = parse_decimal(f[1]), y = parse_decimal(f[2]), h = parse_decimal(f[3]);
    if (!x || !y || !h) return malformed_message(text, "bad POSE numbers");
    return RobotMessage{Pose{*x, *y, *h}};
  }
  if (verb == "OBSTACLE") {
    auto d = n == 2 ? parse_decimal(f[1]) : std::nullopt;
    if (!d || *d < 0) return malformed_message(text, "OBSTACLE distance");
    return RobotMessage{Obstacle{*d}};
  }
  if (verb == "BATTERY") {
    auto mv = n == 2 ? parse_unsigned(f[1], 20000) : std::nullopt;
    if (!mv) return malformed_message(text, "BATTERY millivolts");
    return RobotMessage{Battery{static_cast<int>(*mv)}};
  }
  if (verb == "BUMP" || verb == "SEARCH_END") {
    if (n != 1) return malformed_message(text, "takes no fields");
    return verb == "BUMP" ? RobotMessage{Bump{}} : RobotMessage{SearchEnd{}};
  }
  if (verb == "PING" || verb == "PONG") {
    if (n != 2 || !id(1)) return malformed_message(text, "needs one number");
    const auto v = static_cast<std::uint32_t>(*id(1));
    return verb == "PING" ? RobotMessage{Ping{v}} : RobotMessage{Pong{v}};
  }
  if (verb == "ERR") {
    if (n != 2) return malformed_message(text, "ERR text");
    return RobotMessage{RobotError{std::string(f[1])}};
  }
  return unknown(text);
}

}  // namespace teamd::nxt
