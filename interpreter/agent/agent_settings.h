// The options of one agent: Jason's agent options (TRO, verbose) and teamd's budgets (how
// many events, messages, intentions, how large a term or message) and plan trust.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "logic/solver.h"

namespace teamd {

struct AgentSettings {
  bool tail_recursion = true;  // Jason's TRO (on by default)
  int verbose = 1;             // Jason's verbose option; 0: .print writes raw text
  QueryLimits query_limits;
  std::size_t max_intention_depth = 100'000;      // intended means per intention
  std::size_t max_events = 1'000'000;             // queued events before new ones fail
  std::size_t max_mailbox = 1'000'000;            // queued messages before senders fail
  std::size_t max_loop_iterations = 100'000'000;  // per while/for run, then the step fails
  std::size_t max_intentions = 1'000'000;         // live intentions before `!!g` fails
  // Longest string and longest list `.concat` may build (string doubling, list growth).
  std::size_t max_string_bytes = std::size_t{64} << 20;
  std::size_t max_list_length = 10'000'000;
  // Largest term a step may build, as a walk sees it (Term::size(): shared parts counted
  // each time): f(T, T) doubled 64 times is 64 nodes in memory, 2^64 to print or compare.
  std::size_t max_term_size = 50'000'000;
  // Largest message content a .send or .broadcast may carry, in approximate bytes (16 per
  // term node plus the bytes of strings and atom names); the sender's step fails beyond it.
  std::size_t max_message_bytes = std::size_t{16} << 20;
  // Plans from other agents (tellHow, .add_plan(P, Agent)): accepted from everyone when true,
  // else only from the agents named in trusted_plan_sources; a refusal is logged.
  bool trust_plans_from_others = true;
  std::vector<std::string> trusted_plan_sources;

  bool trusts_plans_from(std::string_view agent) const {
    if (trust_plans_from_others) return true;
    for (const std::string& name : trusted_plan_sources)
      if (name == agent) return true;
    return false;
  }
};

}  // namespace teamd
