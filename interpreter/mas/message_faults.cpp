// The fault-injecting message layer (see message_faults.h).
#include "mas/message_faults.h"

#include <charconv>
#include <cstdio>

namespace teamd {
namespace {

bool to_number(std::string_view text, double& out) {
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && out >= 0;
}

}  // namespace

Expected<MessageFaultOptions> parse_message_faults(std::string_view spec) {
  MessageFaultOptions o;
  o.enabled = true;
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    std::string_view part = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    if (part.empty()) continue;
    const std::size_t eq = part.find('=');
    if (eq == std::string_view::npos)
      return Error{"--message-faults: '" + std::string(part) + "' needs a value"};
    const std::string_view key = part.substr(0, eq), value = part.substr(eq + 1);
    auto bad = [&] {
      return Error{"--message-faults: bad value for " + std::string(key) + ": '" +
                   std::string(value) + "'"};
    };
    if (key == "delay") {
      const std::size_t dash = value.find('-');
      double lo = 0, hi = 0;
      if (dash == std::string_view::npos) {
        if (!to_number(value, hi)) return bad();
      } else if (!to_number(value.substr(0, dash), lo) || !to_number(value.substr(dash + 1), hi) ||
                 hi < lo) {
        return bad();
      }
      o.delay_min_ms = lo;
      o.delay_max_ms = hi;
    } else if (key == "seed") {
      std::uint64_t s = 0;
      auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), s);
      if (ec != std::errc() || ptr != value.data() + value.size()) return bad();
      o.seed = s;
    } else {
      double p = 0;
      if (!to_number(value, p) || p > 1) return bad();
      if (key == "reorder")
        o.reorder = p;
      else if (key == "dup" || key == "duplicate")
        o.duplicate = p;
      else if (key == "drop")
        o.drop = p;
      else
        return Error{"--message-faults: unknown fault '" + std::string(key) +
                     "' (delay, reorder, dup, drop, seed)"};
    }
  }
  return o;
}

std::string describe(const MessageFaultOptions& o) {
  char text[160];
  std::snprintf(text, sizeof text, "delay %g-%g ms, reorder %g, duplicate %g, drop %g, seed %llu",
                o.delay_min_ms, o.delay_max_ms, o.reorder, o.duplicate, o.drop,
                static_cast<unsigned long long>(o.seed));
  return text;
}

MessageFaults::MessageFaults(MessageFaultOptions options)
    : options_(options), random_(options.seed) {}

double MessageFaults::delay() {
  if (options_.delay_max_ms <= 0) return 0;
  std::uniform_real_distribution<double> d(options_.delay_min_ms, options_.delay_max_ms);
  return d(random_);
}

bool MessageFaults::chance(double p) {
  if (p <= 0) return false;
  std::uniform_real_distribution<double> d(0, 1);
  return d(random_) < p;
}

std::vector<double> MessageFaults::deliveries(const Message& message) {
  (void)message;
  std::lock_guard lock(mutex_);
  ++counts_.messages;
  if (chance(options_.drop)) {
    ++counts_.dropped;
    return {};
  }
  std::vector<double> out;
  auto one = [&] {
    double ms = delay();
    if (chance(options_.reorder)) {
      ms += options_.delay_max_ms > 0 ? options_.delay_max_ms : 5;
      ++counts_.reordered;
    }
    if (ms > 0) ++counts_.delayed;
    out.push_back(ms);
  };
  one();
  if (chance(options_.duplicate)) {
    ++counts_.duplicated;
    one();
  }
  return out;
}

MessageFaults::Counts MessageFaults::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

}  // namespace teamd
