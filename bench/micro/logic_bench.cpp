// The logic engine on its own: unification, belief-base look-up in a base of 10,000
// beliefs, and rule evaluation through the query machine (logic/solver.h), with terms
// and clauses built by the public parser (syntax/parse.h).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "logic/belief_base.h"
#include "logic/bindings.h"
#include "logic/solver.h"
#include "logic/unify.h"
#include "syntax/parse.h"

namespace {

using namespace teamd;

Term term(const std::string& text) {
  auto parsed = parse_term(text);
  if (!parsed.ok()) std::abort();
  return *parsed.value;
}

Term formula(const std::string& text) {
  auto parsed = parse_formula(text);
  if (!parsed.ok()) std::abort();
  return *parsed.value;
}

// A query host with a belief base and no internal actions.
class Host : public QueryHost {
 public:
  BeliefBase bb;
  const BeliefBase& belief_base() const override { return bb; }
  Expected<std::unique_ptr<SolutionSource>> formula_action(const Term&, std::uint32_t,
                                                           Bindings&) override {
    return Error{"no internal actions in the benchmark"};
  }
  ArithContext* arith_context() override { return nullptr; }

  // Loads an agent text's beliefs and rules (facts at the back, in source order).
  void load(const std::string& text) {
    ParseOptions options;
    options.warn_singletons = false;
    auto parsed = parse_agent_text(text, "bench.asl", options);
    if (!parsed.ok()) std::abort();
    for (const Clause& c : parsed.value->beliefs) {
      if (c.is_rule())
        bb.add_rule(c);
      else
        bb.add(c.head, BeliefBase::Where::back);
    }
  }
};

const char* const ten_args = "f(1, two, \"three\", 4.5, five, 6, seven, [8], nine, g(10))";

// Two ground 10-argument structures, equal but built separately (no shared nodes), so
// unification walks every argument. Target: under 100 ns.
void BM_UnifyGround10(benchmark::State& state) {
  const Term a = term(ten_args);
  const Term b = term(ten_args);
  Bindings env;
  for (auto _ : state) benchmark::DoNotOptimize(unify(a, 0, b, 0, env));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_UnifyGround10);

// Ten variables against the ground structure: bind all ten, then undo.
void BM_UnifyBind10(benchmark::State& state) {
  const Term pattern = term("f(A, B, C, D, E, F, G, H, I, J)");
  const Term target = term(ten_args);
  Bindings env;
  env.allocate(var_span(pattern));
  const Bindings::Mark mark = env.mark();
  for (auto _ : state) {
    benchmark::DoNotOptimize(unify(pattern, 0, target, 0, env));
    env.undo(mark);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_UnifyBind10);

// Ground structures that differ in the last argument: the failing case.
void BM_UnifyGround10Mismatch(benchmark::State& state) {
  const Term a = term(ten_args);
  const Term b = term("f(1, two, \"three\", 4.5, five, 6, seven, [8], nine, g(11))");
  Bindings env;
  for (auto _ : state) benchmark::DoNotOptimize(unify(a, 0, b, 0, env));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_UnifyGround10Mismatch);

std::string prices(int n) {
  std::string text;
  for (int i = 0; i < n; ++i)
    text += "price(item" + std::to_string(i) + ", " + std::to_string(i % 97) + ")[source(self)].\n";
  return text;
}

// One solution of a query in a base of 10,000 beliefs of one functor and arity (Jason
// indexes by functor and arity too, so it scans the same candidates). Arg: position of
// the wanted belief (0 = the first, 9,999 = the last).
void BM_BeliefLookup10k(benchmark::State& state) {
  Host host;
  host.load(prices(10000));
  const Term query = formula("price(item" + std::to_string(state.range(0)) + ", P)");
  Bindings env;
  env.allocate(var_span(query));
  const Bindings::Mark mark = env.mark();
  for (auto _ : state) {
    {
      Query q(host, env, query, 0);
      if (!q.next()) state.SkipWithError("belief not found");
    }
    env.undo(mark);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_BeliefLookup10k)->Arg(0)->Arg(5000)->Arg(9999);

// A belief looked up among 10,000 beliefs spread over 100 functors (100 each).
void BM_BeliefLookup10kManyKeys(benchmark::State& state) {
  Host host;
  std::string text;
  for (int k = 0; k < 100; ++k)
    for (int i = 0; i < 100; ++i)
      text += "b" + std::to_string(k) + "(" + std::to_string(i) + ", x)[source(self)].\n";
  host.load(text);
  const Term query = formula("b57(50, V)");
  Bindings env;
  env.allocate(var_span(query));
  const Bindings::Mark mark = env.mark();
  for (auto _ : state) {
    {
      Query q(host, env, query, 0);
      if (!q.next()) state.SkipWithError("belief not found");
    }
    env.undo(mark);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_BeliefLookup10kManyKeys);

// Every solution of price(X, P) over the 10,000 beliefs (as .findall or .count do);
// items = solutions.
void BM_BeliefScanAll10k(benchmark::State& state) {
  Host host;
  host.load(prices(10000));
  const Term query = formula("price(X, P)");
  Bindings env;
  env.allocate(var_span(query));
  const Bindings::Mark mark = env.mark();
  std::int64_t solutions = 0;
  for (auto _ : state) {
    {
      Query q(host, env, query, 0);
      while (q.next()) ++solutions;
    }
    env.undo(mark);
  }
  state.SetItemsProcessed(solutions);
}
BENCHMARK(BM_BeliefScanAll10k)->Unit(benchmark::kMicrosecond);

// +b then -b on a base that holds 10,000 beliefs of the same key (added at the front,
// as +b does, then removed).
void BM_BeliefAddRemove10k(benchmark::State& state) {
  Host host;
  host.load(prices(10000));
  const Term belief = term("price(new_item, 42)[source(self)]");
  for (auto _ : state) {
    benchmark::DoNotOptimize(host.bb.add(belief));
    benchmark::DoNotOptimize(host.bb.remove(belief));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_BeliefAddRemove10k);

// A one-clause rule with arithmetic: the cost of calling a rule.
void BM_RuleCall(benchmark::State& state) {
  Host host;
  host.load("limit(10).\nsmall(X) :- limit(L) & X < L.\n");
  const Term query = formula("small(3)");
  Bindings env;
  const Bindings::Mark mark = env.mark();
  for (auto _ : state) {
    {
      Query q(host, env, query, 0);
      if (!q.next()) state.SkipWithError("rule failed");
    }
    env.undo(mark);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_RuleCall);

// A rule over 1,000 facts, all solutions: cheap(X) :- price(X, P) & P < 10.
// items = solutions found (about 100 per query).
void BM_RuleJoin1k(benchmark::State& state) {
  Host host;
  host.load(prices(1000) + "cheap(X) :- price(X, P) & P < 10.\n");
  const Term query = formula("cheap(X)");
  Bindings env;
  env.allocate(var_span(query));
  const Bindings::Mark mark = env.mark();
  std::int64_t solutions = 0;
  for (auto _ : state) {
    {
      Query q(host, env, query, 0);
      while (q.next()) ++solutions;
    }
    env.undo(mark);
  }
  state.SetItemsProcessed(solutions);
}
BENCHMARK(BM_RuleJoin1k)->Unit(benchmark::kMicrosecond);

// A recursive rule, depth 1,000: down(N) :- N > 0 & down(N-1).  items = resolution levels.
void BM_RuleRecursive1k(benchmark::State& state) {
  Host host;
  host.load("down(0).\ndown(N) :- N > 0 & down(N-1).\n");
  const Term query = formula("down(1000)");
  Bindings env;
  const Bindings::Mark mark = env.mark();
  for (auto _ : state) {
    {
      Query q(host, env, query, 0);
      if (!q.next()) state.SkipWithError("rule failed");
    }
    env.undo(mark);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1000);
}
BENCHMARK(BM_RuleRecursive1k)->Unit(benchmark::kMicrosecond);

}  // namespace
