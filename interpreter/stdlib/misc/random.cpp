// .random(X) / .random(X, N) / .random(List, X[, N]) and .set_random_seed(Seed) (Jason's
// random.java, set_random_seed.java). X = a number in [0, 1); with N, backtracks over N
// such numbers (N = 0: endlessly); with a list, X = a random element (N picks when given;
// an empty list fails). All draws come from the agent's generator, the one math.random
// uses, which .set_random_seed reseeds (Jason: the .random action's java.util.Random, whose
// sequence JavaRandom gives: the same seed draws the same numbers as in Jason).
#include <cmath>
#include <cstdint>

#include "agent/action_context.h"
#include "stdlib/misc/misc.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {
namespace {

// Java's (long) cast of a double: towards zero, saturating, NaN to 0.
std::int64_t java_long(double d) {
  if (std::isnan(d)) return 0;
  if (d >= 9223372036854775807.0) return INT64_MAX;
  if (d <= -9223372036854775808.0) return INT64_MIN;
  return static_cast<std::int64_t>(d);
}

}  // namespace

void register_random(IaRegistry& registry) {
  registry.add(".random", [](IaCall& call) {
    if (auto error = check_arity(call, "random", 1, 3)) return std::move(*error);
    const Term first = arg_value(call, 0);
    if (first.is_list()) {
      if (call.arity() < 2 || !arg_value(call, 1).is_var())
        return wrong_argument("random", "second argument must be a variable.");
      if (call.arity() == 3 && !arg_value(call, 2).is_number())
        return wrong_argument("random", "third argument must be a number.");
    } else {
      if (!first.is_var()) return wrong_argument("random", "first argument must be a variable.");
      if (call.arity() == 2 && !arg_value(call, 1).is_number())
        return wrong_argument("random", "second argument must be a number.");
    }
    ActionContext& agent = call.agent();
    if (call.arity() == 1) return truth(unify_arg(call, 0, Term::number(agent.random_unit())));
    std::vector<Term> items;
    int max;
    ArgRef target;
    if (first.is_list()) {
      items = list_items(first);
      if (items.empty()) return IaResult::fail();
      max = call.arity() == 2 ? 1 : java_int(arg_value(call, 2).number_value());
      target = arg_ref(call, 1);
    } else {
      max = java_int(arg_value(call, 1).number_value());
      target = arg_ref(call, 0);
    }
    int drawn = 0;
    ActionContext* owner = &agent;
    return IaResult::solutions(generator([items, max, target, drawn, owner](Bindings& env) mutable {
      if (!(drawn < max || max == 0) || owner->stopped()) return false;
      ++drawn;
      Term value;
      if (items.empty()) {
        value = Term::number(owner->random_unit());
      } else {
        value = items[static_cast<std::size_t>(
            owner->rng().next_int(static_cast<std::int32_t>(items.size())))];
      }
      unify_ref(env, target, value);
      return true;
    }));
  });
  registry.add(".set_random_seed", [](IaCall& call) {
    if (call.arity() == 0) return java_exception();
    const Term seed = arg_value(call, 0);
    if (!seed.is_number()) return java_exception();  // a cast to NumberTerm in Jason
    call.agent().rng().set_seed(java_long(seed.number_value()));
    return IaResult::success();
  });
}

}  // namespace teamd::stdlib
