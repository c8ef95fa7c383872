// C++ internal actions of the teamwork library (teamwork/teamwork.asl):
//
//   teamwork.missing(Required, Available, Missing)
//       Missing = the requirements of Required not in Available, as a set (sorted in
//       Jason's standard order, no duplicates): the same result as .difference. A counted
//       requirement count(R, K) (K members with R) in Required counts Available's R as one:
//       count(R, K-1) remains (R when K-1 is 1).
//   teamwork.cover(Missing, Offers, Team [, Policy])
//       Offers = [[Agent, Provides], ...] (the volunteers' proposals). Team = the members
//       chosen to cover every requirement of Missing, as [[Agent, Assigned], ...] sorted by
//       agent name, where Assigned = Provides ∩ Missing. Policy `minimal` (the default):
//       the fewest members; among covers of that size the first in name order (agents
//       compared in Jason's order, then combinations in index order). Policy `all`: every
//       volunteer that provides something missing, when together they cover it. Policy
//       `cheapest`: offers may be [Agent, Provides, Cost] (a number; 0 when absent); the
//       cover of least total cost, ties by fewer members, then name order. An entry
//       count(R, K) of Missing needs K distinct members providing R (an agent counts once).
//       Fails when no cover exists. Missing = [] gives Team = [].
//   teamwork.mission_ms(RealMs, MissionMs)
//       MissionMs = the mission time that RealMs of real time takes at the MAS's --speed
//       (the library's real-time floors on its timeouts).
//
// teamwork.asl has AgentSpeak fallbacks with the same results, used when these actions
// are not registered. Thread-safe: the actions are pure functions of their arguments.
#pragma once

#include <teamd/internal_actions.h>
#include <teamd/teamwork.h>  // register_teamwork_actions
#include <teamd/term.h>

#include <optional>
#include <vector>

namespace teamd {
namespace teamwork {

struct Offer {
  Term agent;
  std::vector<Term> provides;
  double cost = 0;  // the volunteer's bid (policy cheapest)
};

enum class CoverPolicy { minimal, all, cheapest };

// Required minus available, as a sorted set.
std::vector<Term> missing(const std::vector<Term>& required, const std::vector<Term>& available);

// The cover described above; nullopt when the offers cannot cover `missing`.
std::optional<std::vector<Offer>> cover(const std::vector<Term>& missing, std::vector<Offer> offers,
                                        CoverPolicy policy = CoverPolicy::minimal);

// Offers with more volunteers than this are covered greedily (most new requirements
// first, ties by name) instead of by exhaustive search.
inline constexpr std::size_t kExhaustiveCoverLimit = 20;

}  // namespace teamwork
}  // namespace teamd
