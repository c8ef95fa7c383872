// Runs a query over an internal action's bindings and copies terms out of each solution,
// as Jason's `var.capply(solution)` in .findall, .setof, .min: variables of the caller stay
// linked to the caller; variables created inside the query (rule clauses) become fresh
// variables of the caller, distinct per solution. The query's own bindings are undone
// when it ends. Thread: the calling agent's only.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>

#include "agent/internal_action.h"

namespace teamd::stdlib {

class SolutionCollector {
 public:
  explicit SolutionCollector(const IaCall& call);

  // Calls `on_solution` for each solution of `formula` (a raw argument of the call, at
  // the call's offset), then undoes the query and allocates the fresh variables. Returns
  // the query's error, if it stopped with one.
  std::optional<Error> for_each(const Term& formula,
                                const std::function<void(SolutionCollector&)>& on_solution);

  // During a solution: `t` (a raw argument at the call's offset) under its bindings.
  Term take(const Term& t) { return copy(t, offset_); }

 private:
  Term copy(const Term& t, std::uint32_t offset);

  const IaCall& call_;
  Bindings& env_;
  std::uint32_t offset_;
  Bindings::Mark mark_;
  std::uint32_t limit_;                                       // slots below it are the caller's
  std::uint32_t fresh_ = 0;                                   // fresh variables handed out so far
  std::unordered_map<std::uint32_t, std::uint32_t> renamed_;  // this solution's query slots
};

}  // namespace teamd::stdlib
