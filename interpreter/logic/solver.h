// Lazy, backtracking evaluation of logical formulas (plan contexts, rule bodies, test
// goals, conditions): conjunction, disjunction, `not` as negation as failure,
// relational operators, belief and rule look-up, and internal actions used as formulas.
// An explicit goal list and choice-point stack: deep recursion costs heap, not C++ stack.
#pragma once

#include <boost/container/small_vector.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "logic/arith.h"
#include "logic/belief_base.h"
#include "logic/bindings.h"
#include "util/expected.h"

namespace teamd {

// Solutions of an internal action used as a formula (.member, .range, .intend ...):
// each next() binds the next solution; the solver undoes bindings between calls.
class SolutionSource {
 public:
  virtual ~SolutionSource() = default;
  virtual bool next(Bindings& env) = 0;
  // Set when the action failed with an error rather than running out of solutions.
  virtual std::optional<Error> error() const { return std::nullopt; }
};

// What a query sees of its agent.
class QueryHost {
 public:
  virtual ~QueryHost() = default;
  virtual const BeliefBase& belief_base() const = 0;
  virtual Expected<std::unique_ptr<SolutionSource>> formula_action(const Term& literal,
                                                                   std::uint32_t offset,
                                                                   Bindings& env) = 0;
  virtual ArithContext* arith_context() = 0;
};

struct QueryLimits {
  std::uint64_t max_steps = 50'000'000;  // resolution steps per query before an error
  // Binding slots, open choice points, or pending goals of one query before an error: what
  // bounds the memory of recursive rules (q(N) :- q(N+1), p :- p & p, p :- p. p.).
  std::uint64_t max_size = 1'000'000;
};

class Query {
 public:
  Query(QueryHost& host, Bindings& env, const Term& formula, std::uint32_t offset,
        QueryLimits limits = {});
  ~Query();
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;

  // Finds the next solution, leaving its bindings in env; false when there is none more
  // (or an error stopped the search: see error()).
  bool next();
  const std::optional<Error>& error() const { return error_; }

  struct Goal;
  using GoalPtr = std::shared_ptr<const Goal>;
  class Alternatives;

 private:
  friend class ClauseAlternatives;
  friend class DisjunctionAlternatives;
  friend class ActionAlternatives;

  struct ChoicePoint {
    Bindings::Mark mark;
    GoalPtr continuation;
    std::unique_ptr<Alternatives> alternatives;
  };

  bool run();
  bool backtrack();
  // Solves one goal: true to go on with continuation_, false to backtrack.
  bool step(const Term& formula, std::uint32_t offset);
  bool solve_expr(const Term& expr, std::uint32_t offset);
  bool solve_relation(const Term& expr, std::uint32_t offset);
  bool solve_literal(const Term& literal, std::uint32_t offset);
  bool push_choice(std::unique_ptr<Alternatives> alternatives);
  void push_goal(const Term& formula, std::uint32_t offset);
  bool fail_with(std::string message);

  QueryHost& host_;
  Bindings& env_;
  Term formula_;
  std::uint32_t offset_;
  QueryLimits limits_;
  std::uint64_t steps_ = 0;
  bool started_ = false;
  bool exhausted_ = false;
  Bindings::Mark start_;  // the bindings before the first solution
  GoalPtr continuation_;
  // Inline while few: a context query over facts (`next(N)`) allocates no stack for them.
  boost::container::small_vector<ChoicePoint, 4> choices_;
  std::optional<Error> error_;
};

// Convenience: true when the formula has at least one solution (bindings kept).
Expected<bool> holds(QueryHost& host, Bindings& env, const Term& formula, std::uint32_t offset);

}  // namespace teamd
