// .time(H, M, S[, MS]), .date(Y, M, D) (Jason's time.java, date.java): the local wall-clock
// time and date, advanced at the MAS clock's speed (speed 1: the real time); and
// .nano_time(T) (Jason's nano_time.java): a nanosecond counter, here mission time.
#include <chrono>
#include <cmath>
#include <ctime>

#include "agent/action_context.h"
#include "stdlib/misc/misc.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {
namespace {

struct LocalTime {
  std::tm tm{};
  int millisecond = 0;
};

// Wall-clock now, shifted by how much further mission time has run than real time.
LocalTime local_now(const IaCall& call) {
  const Clock& clock = call.agent().clock();
  const double mission_ms = clock.now_ms();
  const double shift_ms = mission_ms - mission_ms / clock.speed();
  const auto now = std::chrono::system_clock::now() +
                   std::chrono::duration_cast<std::chrono::system_clock::duration>(
                       std::chrono::duration<double, std::milli>(shift_ms));
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
  const std::time_t seconds = static_cast<std::time_t>(ms / 1000);
  LocalTime out;
  localtime_r(&seconds, &out.tm);
  out.millisecond = static_cast<int>(ms % 1000);
  return out;
}

Term number(int value) { return Term::number(static_cast<double>(value)); }

}  // namespace

void register_clock(IaRegistry& registry) {
  registry.add(".time", [](IaCall& call) {
    if (auto error = check_arity(call, "time", 3, 4)) return std::move(*error);
    const LocalTime now = local_now(call);
    bool ok = unify_arg(call, 0, number(now.tm.tm_hour)) &&
              unify_arg(call, 1, number(now.tm.tm_min)) &&
              unify_arg(call, 2, number(now.tm.tm_sec));
    if (call.arity() == 4) ok = ok && unify_arg(call, 3, number(now.millisecond));
    return truth(ok);
  });
  registry.add(".date", [](IaCall& call) {
    if (auto error = check_arity(call, "date", 3, 3)) return std::move(*error);
    const LocalTime now = local_now(call);
    return truth(unify_arg(call, 0, number(now.tm.tm_year + 1900)) &&
                 unify_arg(call, 1, number(now.tm.tm_mon + 1)) &&
                 unify_arg(call, 2, number(now.tm.tm_mday)));
  });
  registry.add(".nano_time", [](IaCall& call) {
    if (auto error = check_arity(call, "nano_time", 1, 1)) return std::move(*error);
    const double ns = std::floor(call.agent().clock().now_ms() * 1e6);
    return truth(unify_arg(call, 0, Term::number(ns)));
  });
}

}  // namespace teamd::stdlib
