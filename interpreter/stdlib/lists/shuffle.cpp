// .shuffle(List, Shuffled) (Jason's shuffle.java): the elements in a random order, as
// Collections.shuffle makes it, from a generator of its own (Jason's is unseeded, so the order
// is never reproducible), not the agent's: a .shuffle leaves the numbers .random and
// math.random draw after .set_random_seed as they are in Jason.
#include <random>

#include "agent/action_context.h"
#include "stdlib/lists/lists.h"
#include "stdlib/support/ia_support.h"
#include "util/java_random.h"

namespace teamd::stdlib {
namespace {

JavaRandom& shuffle_generator() {
  thread_local JavaRandom generator(static_cast<std::int64_t>(std::random_device{}()) << 32 ^
                                    static_cast<std::int64_t>(std::random_device{}()));
  return generator;
}

}  // namespace

void register_shuffle(IaRegistry& registry) {
  registry.add(".shuffle", [](IaCall& call) {
    if (auto error = check_arity(call, "shuffle", 2, 2)) return std::move(*error);
    const Term list = arg_value(call, 0);
    if (!list.is_list()) return wrong_argument("shuffle", "first argument must be a list");
    std::vector<Term> items = list_items(list);
    JavaRandom& random = shuffle_generator();
    for (std::size_t i = items.size(); i > 1; --i)
      std::swap(items[i - 1],
                items[static_cast<std::size_t>(random.next_int(static_cast<std::int32_t>(i)))]);
    return truth(unify_arg(call, 1, Term::list(items)));
  });
}

}  // namespace teamd::stdlib
