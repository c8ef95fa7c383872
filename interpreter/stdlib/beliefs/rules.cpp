// .relevant_rules(Pattern, List) and .list_rules: the agent's rules as rule terms
// `{ head :- body }` (sources taken off the head, as Jason's delSources), and printed as
// Jason prints them, in the order of Jason's belief base (see jason_rule_order).
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>

#include "agent/action_context.h"
#include "logic/unify.h"
#include "stdlib/beliefs/beliefs.h"
#include "terms/rule_term.h"
#include "terms/term_print.h"

namespace teamd::stdlib {
namespace {

// Java's String.hashCode (of the UTF-8 bytes: the same for ASCII names).
std::int32_t java_string_hash(std::string_view s) {
  std::uint32_t h = 0;
  for (unsigned char c : s) h = 31 * h + c;
  return static_cast<std::int32_t>(h);
}

// Jason keeps a belief base's keys (PredicateIndicator: functor, arity, namespace) in a
// ConcurrentHashMap and lists beliefs key by key in the map's order: the table bucket of
// the key's spread hash (16 buckets, doubled whenever 3/4 are used).
std::uint32_t jason_bucket(const Term& head, std::size_t table) {
  static const std::int32_t default_ns = java_string_hash("default");
  std::string functor(atom_name(head.functor()));
  if (head.negated()) functor = "~" + functor;
  std::uint32_t t =
      31u * static_cast<std::uint32_t>(head.arity()) * static_cast<std::uint32_t>(default_ns);
  t = 31u * t + static_cast<std::uint32_t>(java_string_hash(functor));
  const std::uint32_t spread = (t ^ (t >> 16)) & 0x7fffffffu;
  return spread & static_cast<std::uint32_t>(table - 1);
}

// Every rule of the agent (or those of `pattern`'s key), in Jason's order.
std::vector<BeliefPtr> rules_in_order(const BeliefBase& base, const Term* pattern) {
  std::vector<BeliefPtr> beliefs;
  if (pattern) {
    const BeliefSnapshot key = base.candidates(*pattern);
    if (key) beliefs.assign(key->begin(), key->end());
  } else {
    beliefs = base.all();
  }
  // Group by key, keeping each key's own order.
  std::map<std::tuple<AtomId, std::size_t, bool>, std::vector<BeliefPtr>> keys;
  for (const BeliefPtr& b : beliefs)
    keys[{b->literal.functor(), b->literal.arity(), b->literal.negated()}].push_back(b);
  std::size_t table = 16;
  while (keys.size() >= table * 3 / 4) table *= 2;
  std::vector<std::pair<std::pair<std::uint32_t, std::string>, const std::vector<BeliefPtr>*>>
      order;
  for (const auto& [key, list] : keys) {
    const Term& head = list.front()->literal;
    order.push_back({{jason_bucket(head, table), std::string(atom_name(head.functor()))}, &list});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<BeliefPtr> out;
  for (const auto& [where, list] : order)
    for (const BeliefPtr& b : *list)
      if (b->is_rule()) out.push_back(b);
  return out;
}

// { head :- body } with the head's source annotations taken off, its variables at
// `offset` in `env`.
Term rule_term(const Belief& rule, std::uint32_t offset, const Bindings& env) {
  const Term head = remove_sources(rule.literal);
  return instantiate(Term::structure(rule_functor, {head, rule.body}), offset, env);
}

IaResult relevant_rules(IaCall& call) {
  if (call.arity() != 2)
    return IaResult::error("Wrong number of arguments for internal action 'relevant_rules'",
                           "wrong_arguments");
  const Term pattern = call.arg(0);
  const bool any = pattern.is_var();
  if (!any && !pattern.is_literal()) {
    call.agent().print("Error in internal action 'relevant_rules'! java.lang.ClassCastException");
    return IaResult::fail();
  }
  const std::uint32_t pattern_span = var_span(pattern);
  std::vector<Term> items;
  Bindings env;
  for (const BeliefPtr& rule : rules_in_order(call.agent().beliefs(), any ? nullptr : &pattern)) {
    if (!any) {  // Jason: the pattern unifies with the rule (as a literal, its head)
      Bindings test;
      test.allocate(pattern_span + rule->var_count);
      if (!unify(pattern, 0, rule->literal, pattern_span, test)) continue;
    }
    const std::uint32_t offset = rule->var_count ? env.allocate(rule->var_count) : 0;
    items.push_back(rule_term(*rule, offset, env));
  }
  return call.unify_arg(1, resolve(Term::list(std::span<const Term>(items)), 0, env))
             ? IaResult::success()
             : IaResult::fail();
}

// Jason logs each rule as Rule.toString: `head[annots] :- body`.
IaResult list_rules(IaCall& call) {
  for (const BeliefPtr& rule : rules_in_order(call.agent().beliefs(), nullptr))
    call.agent().print(to_string(rule->literal) + " :- " + to_string(rule->body));
  return IaResult::success();
}

}  // namespace

void register_rules(IaRegistry& registry) {
  registry.add(".relevant_rules", relevant_rules);
  registry.add(".list_rules", list_rules);
}

}  // namespace teamd::stdlib
