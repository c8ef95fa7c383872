// Parsing --faults.
#include "fake/fault_plan.h"

#include <vector>

#include "protocol/text_fields.h"

namespace teamd::nxt {

bool FaultPlan::any() const {
  return drop_after_msgs || drop_after_s > 0 || drop_prob > 0 || drop_every_s > 0 ||
         corrupt_prob > 0 || refuse_s > 0 || delay_ms > 0 || stall_after_msgs || split ||
         corrupt_at || garbage_at || oversize_at || eos_at || unknown_at || truncate_at;
}

Result<FaultPlan> parse_fault_plan(std::string_view spec) {
  FaultPlan f;
  std::size_t start = 0;
  while (start < spec.size()) {
    auto comma = spec.find(',', start);
    if (comma == std::string_view::npos) comma = spec.size();
    const auto item = spec.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const auto bad = [&](const char* why) {
      return make_error(ErrorKind::malformed_message,
                        "--faults: '" + std::string(item) + "': " + why);
    };
    if (eq == std::string_view::npos) return bad("expected key=value");
    const auto key = item.substr(0, eq), value = item.substr(eq + 1);
    const auto num = parse_decimal(value);
    const auto count = parse_unsigned(value);
    if (key == "stall_after_msgs") {
      const auto colon = value.find(':');
      auto n = parse_unsigned(value.substr(0, colon));
      auto ms =
          colon == std::string_view::npos ? std::nullopt : parse_decimal(value.substr(colon + 1));
      if (!n || !ms) return bad("expected stall_after_msgs=N:MS");
      f.stall_after_msgs = *n;
      f.stall_ms = *ms;
      continue;
    }
    const bool wants_count = key != "drop_after_s" && key != "drop_prob" && key != "refuse_s" &&
                             key != "delay_ms" && key != "drop_every_s" && key != "corrupt_prob";
    if (wants_count ? !count : !num || *num < 0) return bad("bad number");
    if (key == "drop_after_msgs")
      f.drop_after_msgs = *count;
    else if (key == "drop_after_s")
      f.drop_after_s = *num;
    else if (key == "drop_prob")
      f.drop_prob = *num;
    else if (key == "drop_every_s")
      f.drop_every_s = *num;
    else if (key == "corrupt_prob")
      f.corrupt_prob = *num;
    else if (key == "refuse_s")
      f.refuse_s = *num;
    else if (key == "delay_ms")
      f.delay_ms = *num;
    else if (key == "split")
      f.split = *count;
    else if (key == "corrupt_at")
      f.corrupt_at = *count;
    else if (key == "garbage_at")
      f.garbage_at = *count;
    else if (key == "oversize_at")
      f.oversize_at = *count;
    else if (key == "eos_at")
      f.eos_at = *count;
    else if (key == "unknown_at")
      f.unknown_at = *count;
    else if (key == "truncate_at")
      f.truncate_at = *count;
    else
      return bad("unknown fault");
  }
  if (f.drop_prob > 1)
    return make_error(ErrorKind::malformed_message, "--faults: drop_prob must be 0..1");
  if (f.corrupt_prob > 1)
    return make_error(ErrorKind::malformed_message, "--faults: corrupt_prob must be 0..1");
  return f;
}

}  // namespace teamd::nxt
