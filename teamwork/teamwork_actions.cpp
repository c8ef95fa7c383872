// teamwork.missing and teamwork.cover (see teamwork_actions.h).
#include "teamwork_actions.h"

#include <algorithm>
#include <string>

namespace teamd {
namespace teamwork {
namespace {

int jason_compare(const Term& a, const Term& b) { return compare_in_jason_order(a, b); }

// Java's TreeSet of the items: sorted in Jason's order, the first of each equal run kept.
std::vector<Term> jason_set(const std::vector<Term>& items) {
  std::vector<Term> out = items;
  std::stable_sort(out.begin(), out.end(),
                   [](const Term& a, const Term& b) { return jason_compare(a, b) < 0; });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Term& a, const Term& b) { return jason_compare(a, b) == 0; }),
            out.end());
  return out;
}

bool contains(const std::vector<Term>& set, const Term& t) {
  return std::any_of(set.begin(), set.end(),
                     [&](const Term& x) { return jason_compare(x, t) == 0; });
}

std::vector<Term> intersection(const std::vector<Term>& a, const std::vector<Term>& b) {
  std::vector<Term> out;
  for (const Term& t : jason_set(a))
    if (contains(b, t)) out.push_back(t);
  return out;
}

// Offers merged per agent, restricted to the missing requirements, empty ones dropped,
// sorted by agent.
std::vector<Offer> normalise(const std::vector<Term>& missing, std::vector<Offer> offers) {
  std::stable_sort(offers.begin(), offers.end(), [](const Offer& a, const Offer& b) {
    return jason_compare(a.agent, b.agent) < 0;
  });
  std::vector<Offer> merged;
  for (Offer& o : offers) {
    if (!merged.empty() && jason_compare(merged.back().agent, o.agent) == 0) {
      auto& p = merged.back().provides;
      p.insert(p.end(), o.provides.begin(), o.provides.end());
      merged.back().cost = std::min(merged.back().cost, o.cost);
    } else {
      merged.push_back(std::move(o));
    }
  }
  std::vector<Offer> out;
  for (Offer& o : merged) {
    o.provides = intersection(o.provides, missing);
    if (!o.provides.empty()) out.push_back(std::move(o));
  }
  return out;
}

// A missing requirement and how many distinct members must provide it: `R` is one,
// `count(R, K)` (K a number) is K. Needs are merged by name (the largest count) and sorted
// by name.
struct Need {
  Term name;
  std::size_t count = 1;
};

std::optional<Need> as_counted(const Term& t) {
  const Term* name = nullptr;
  const Term* k = nullptr;
  if (t.is_structure() && t.arity() == 2 && atom_name(t.functor()) == "count")
    name = &t.arg(0), k = &t.arg(1);
  if (name == nullptr || !k->is_number() || k->number_value() < 1) return std::nullopt;
  return Need{*name, static_cast<std::size_t>(k->number_value())};
}

std::vector<Need> needs_of(const std::vector<Term>& missing) {
  std::vector<Need> raw;
  for (const Term& t : missing) raw.push_back(as_counted(t).value_or(Need{t, 1}));
  std::stable_sort(raw.begin(), raw.end(),
                   [](const Need& a, const Need& b) { return jason_compare(a.name, b.name) < 0; });
  std::vector<Need> out;
  for (Need& n : raw) {
    if (!out.empty() && jason_compare(out.back().name, n.name) == 0)
      out.back().count = std::max(out.back().count, n.count);
    else
      out.push_back(std::move(n));
  }
  return out;
}

std::vector<Term> names_of(const std::vector<Need>& needs) {
  std::vector<Term> out;
  for (const Need& n : needs) out.push_back(n.name);
  return out;
}

// Every need has at least its count of distinct chosen members providing it.
bool covers(const std::vector<Need>& needs, const std::vector<const Offer*>& chosen) {
  for (const Need& n : needs) {
    std::size_t found = 0;
    for (const Offer* o : chosen)
      if (contains(o->provides, n.name) && ++found >= n.count) break;
    if (found < n.count) return false;
  }
  return true;
}

// Combinations of k of n indices in lexicographic order; the first covering one.
std::optional<std::vector<std::size_t>> first_cover_of_size(const std::vector<Need>& needs,
                                                            const std::vector<Offer>& offers,
                                                            std::size_t k) {
  const std::size_t n = offers.size();
  std::vector<std::size_t> idx(k);
  for (std::size_t i = 0; i < k; ++i) idx[i] = i;
  std::vector<const Offer*> chosen(k);
  while (true) {
    for (std::size_t i = 0; i < k; ++i) chosen[i] = &offers[idx[i]];
    if (covers(needs, chosen)) return idx;
    // Next combination.
    std::size_t i = k;
    while (i > 0 && idx[i - 1] == n - k + (i - 1)) --i;
    if (i == 0) return std::nullopt;
    ++idx[i - 1];
    for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

// Most still-needed requirements first (a member counts once towards each), ties by name.
std::optional<std::vector<Offer>> greedy(std::vector<Need> left, const std::vector<Offer>& offers) {
  std::vector<bool> used(offers.size(), false);
  std::vector<std::size_t> picked;
  auto open = [&] {
    return std::any_of(left.begin(), left.end(), [](const Need& n) { return n.count > 0; });
  };
  while (open()) {
    std::size_t best = offers.size(), best_gain = 0;
    for (std::size_t i = 0; i < offers.size(); ++i) {
      if (used[i]) continue;
      std::size_t gain = 0;
      for (const Need& n : left)
        if (n.count > 0 && contains(offers[i].provides, n.name)) ++gain;
      if (gain > best_gain) best = i, best_gain = gain;
    }
    if (best == offers.size()) return std::nullopt;
    used[best] = true;
    picked.push_back(best);
    for (Need& n : left)
      if (n.count > 0 && contains(offers[best].provides, n.name)) --n.count;
  }
  std::sort(picked.begin(), picked.end());
  std::vector<Offer> team;
  for (std::size_t i : picked) team.push_back(offers[i]);
  return team;
}

}  // namespace

Term counted(const Term& name, std::size_t count) {
  if (count == 1) return name;
  return Term::structure(intern("count"), {name, Term::number(static_cast<double>(count))});
}

std::vector<Term> missing(const std::vector<Term>& required, const std::vector<Term>& available) {
  std::vector<Term> out;
  for (const Need& n : needs_of(required)) {
    const std::size_t have = contains(available, n.name) ? 1 : 0;
    if (n.count > have) out.push_back(counted(n.name, n.count - have));
  }
  return out;
}

std::optional<std::vector<Offer>> cover(const std::vector<Term>& missing_reqs,
                                        std::vector<Offer> offers, CoverPolicy policy) {
  const std::vector<Need> need = needs_of(missing_reqs);
  if (need.empty()) return std::vector<Offer>{};
  std::vector<Offer> usable = normalise(names_of(need), std::move(offers));
  if (policy == CoverPolicy::all) {
    std::vector<const Offer*> all;
    for (const Offer& o : usable) all.push_back(&o);
    if (!covers(need, all)) return std::nullopt;
    return usable;
  }
  if (usable.size() > kExhaustiveCoverLimit) return greedy(need, usable);
  if (policy == CoverPolicy::cheapest) {
    std::optional<std::vector<std::size_t>> best;
    double best_cost = 0;
    const std::size_t n = usable.size();
    for (std::size_t k = 1; k <= n; ++k) {
      std::vector<std::size_t> idx(k);
      for (std::size_t i = 0; i < k; ++i) idx[i] = i;
      std::vector<const Offer*> chosen(k);
      while (true) {
        double cost = 0;
        for (std::size_t i = 0; i < k; ++i)
          chosen[i] = &usable[idx[i]], cost += usable[idx[i]].cost;
        if ((!best || cost < best_cost) && covers(need, chosen)) best = idx, best_cost = cost;
        std::size_t i = k;
        while (i > 0 && idx[i - 1] == n - k + (i - 1)) --i;
        if (i == 0) break;
        ++idx[i - 1];
        for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
      }
    }
    if (!best) return std::nullopt;
    std::vector<Offer> team;
    for (std::size_t i : *best) team.push_back(usable[i]);
    return team;
  }
  for (std::size_t k = 1; k <= usable.size(); ++k) {
    if (auto idx = first_cover_of_size(need, usable, k)) {
      std::vector<Offer> team;
      for (std::size_t i : *idx) team.push_back(usable[i]);
      return team;
    }
  }
  return std::nullopt;
}

}  // namespace teamwork

// The actions, on the public internal-action API (<teamd/internal_actions.h>).
namespace {

ActionResult missing_action(ActionCall& call) {
  if (auto error = ActionResult::check_arity(call, "teamwork.missing", 3, 3))
    return std::move(*error);
  const Term required = call.arg(0);
  const Term available = call.arg(1);
  if (!required.is_list())
    return ActionResult::wrong_argument("teamwork.missing",
                                        "the required requirements must be a list");
  if (!available.is_list())
    return ActionResult::wrong_argument("teamwork.missing",
                                        "the available requirements must be a list");
  return ActionResult::truth(call.unify_arg(
      2, Term::list(teamwork::missing(list_items(required), list_items(available)))));
}

ActionResult cover_action(ActionCall& call) {
  if (auto error = ActionResult::check_arity(call, "teamwork.cover", 3, 4))
    return std::move(*error);
  const Term missing = call.arg(0);
  const Term offers = call.arg(1);
  if (!missing.is_list())
    return ActionResult::wrong_argument("teamwork.cover",
                                        "the missing requirements must be a list");
  if (!offers.is_list())
    return ActionResult::wrong_argument("teamwork.cover",
                                        "the offers must be a list of [Agent, Provides]");
  teamwork::CoverPolicy policy = teamwork::CoverPolicy::minimal;
  if (call.arity() == 4) {
    const Term p = call.arg(3);
    if (p.is_atom() && atom_name(p.atom_id()) == "all") {
      policy = teamwork::CoverPolicy::all;
    } else if (p.is_atom() && atom_name(p.atom_id()) == "cheapest") {
      policy = teamwork::CoverPolicy::cheapest;
    } else if (!(p.is_atom() && atom_name(p.atom_id()) == "minimal")) {
      return ActionResult::wrong_argument(
          "teamwork.cover", "the policy must be minimal, all or cheapest, got " + to_string(p));
    }
  }
  std::vector<teamwork::Offer> list;
  for (const Term& o : list_items(offers)) {
    std::vector<Term> pair = o.is_list() ? list_items(o) : std::vector<Term>{};
    if (pair.size() < 2 || pair.size() > 3 || !pair[1].is_list() ||
        (pair.size() == 3 && !pair[2].is_number()))
      return ActionResult::wrong_argument(
          "teamwork.cover",
          "an offer must be [Agent, Provides] or [Agent, Provides, Cost], got " + to_string(o));
    list.push_back({pair[0], list_items(pair[1]), pair.size() == 3 ? pair[2].number_value() : 0.0});
  }
  auto team = teamwork::cover(list_items(missing), std::move(list), policy);
  if (!team) return ActionResult::fail();
  std::vector<Term> members;
  for (const teamwork::Offer& m : *team)
    members.push_back(Term::list({m.agent, Term::list(m.provides)}));
  return ActionResult::truth(call.unify_arg(2, Term::list(members)));
}

ActionResult mission_ms_action(ActionCall& call) {
  if (auto error = ActionResult::check_arity(call, "teamwork.mission_ms", 2, 2))
    return std::move(*error);
  const Term real = call.arg(0);
  if (!real.is_number())
    return ActionResult::wrong_argument("teamwork.mission_ms",
                                        "the real time must be a number of ms");
  const double mission = real.number_value() * call.clock().speed();
  return ActionResult::truth(call.unify_arg(1, Term::number(mission)));
}

}  // namespace

void register_teamwork_actions(ActionRegistry& registry) {
  registry.add("teamwork.missing", CppAction(missing_action));
  registry.add("teamwork.cover", CppAction(cover_action));
  registry.add("teamwork.mission_ms", CppAction(mission_ms_action));
}

}  // namespace teamd
