// Per-agent budgets (AgentSettings, issue 14): the term-size check of a step, and which
// failures are budgets (an unhandled one makes the run end with status 6).
#pragma once

#include <optional>

#include "agent/internal_action.h"
#include "logic/bindings.h"
#include "program/plan.h"

namespace teamd {

// term_too_big when `step` is an action, internal action, goal, test goal or belief change
// whose term would have more than `limit` nodes when printed, compared, stored or copied
// (shared parts counted each time they are reached: f(T, T) doubled 64 times is 64 nodes in
// memory and 2^64 to walk); nothing when it fits or the step builds no term.
std::optional<Failure> step_term_too_big(const Step& step, const Bindings& env, std::size_t limit);

// The budget a failure is (its error id: loop_limit, term_too_big ...; query_limit for a
// query past max_query_steps or max_query_size), or nothing for an ordinary failed step.
std::optional<AtomId> budget_of(const Failure& failure);

}  // namespace teamd
