// The query machine: goals are a shared linked list (the continuation), choice points
// hold a trail mark, the continuation to restore, and a generator of alternatives.
#include "logic/solver.h"

#include <optional>
#include <utility>

#include "logic/unify.h"
#include "terms/annotated_var.h"
#include "terms/namespace.h"
#include "terms/plan_term.h"
#include "terms/term_order.h"
#include "terms/term_print.h"

namespace teamd {

struct Query::Goal {
  Term formula;
  std::uint32_t offset;
  GoalPtr next;
  std::uint64_t depth = 1;  // goals in the continuation from this one on
};

class Query::Alternatives {
 public:
  virtual ~Alternatives() = default;
  // Called with the continuation restored; undoes bindings to `base` (or to a later mark
  // of its own, when it is part-way through an alternative) before binding the next.
  virtual bool next(Query& q) = 0;
  Bindings::Mark base;
  // True when no further alternative can come (the choice point can be dropped early).
  virtual bool exhausted() const { return false; }
};

// Enumerates, in order, every way of matching each annotation of the pattern with a
// distinct annotation of the target (Jason backtracks over annotations in queries).
// Outside the anonymous namespace: ClauseAlternatives (a friend of Query) holds one.
class AnnotationMatcher {
 public:
  AnnotationMatcher(const Term& pattern_annots, std::uint32_t po, const Term& target_annots,
                    std::uint32_t to, const Bindings& env) {
    for (auto c = env.deref(pattern_annots, po); c.term->is_cons();
         c = env.deref(c.term->tail(), c.offset))
      pattern_.push_back({c.term->head(), c.offset});
    for (auto c = env.deref(target_annots, to); c.term->is_cons();
         c = env.deref(c.term->tail(), c.offset))
      target_.push_back({c.term->head(), c.offset});
    choice_.assign(pattern_.size(), -1);
    marks_.resize(pattern_.size());
  }

  bool next(Bindings& env) {
    const int n = static_cast<int>(pattern_.size());
    if (n == 0) {
      const bool first = !started_;
      started_ = true;
      return first;
    }
    int level;
    if (!started_) {
      started_ = true;
      level = 0;
      marks_[0] = env.mark();
    } else {
      level = n - 1;
    }
    while (level >= 0) {
      env.undo(marks_[level]);
      bool advanced = false;
      for (int j = choice_[level] + 1; j < static_cast<int>(target_.size()); ++j) {
        if (used_by_lower(level, j)) continue;
        if (unify(pattern_[level].term, pattern_[level].offset, target_[j].term, target_[j].offset,
                  env)) {
          choice_[level] = j;
          advanced = true;
          break;
        }
      }
      if (!advanced) {
        choice_[level] = -1;
        --level;
        continue;
      }
      if (level == n - 1) return true;
      ++level;
      marks_[level] = env.mark();
      choice_[level] = -1;
    }
    return false;
  }

 private:
  struct Molecule {
    Term term;
    std::uint32_t offset;
  };
  bool used_by_lower(int level, int j) const {
    for (int k = 0; k < level; ++k)
      if (choice_[k] == j) return true;
    return false;
  }
  std::vector<Molecule> pattern_;
  std::vector<Molecule> target_;
  std::vector<int> choice_;
  std::vector<Bindings::Mark> marks_;
  bool started_ = false;
};

namespace {

bool annots_have_var_tail(const Term& annots) {
  const Term* c = &annots;
  while (c->is_cons()) c = &c->tail();
  return c->is_var();
}

}  // namespace

// Beliefs and rules for a literal, one candidate after another.
class ClauseAlternatives final : public Query::Alternatives {
 public:
  ClauseAlternatives(Term literal, std::uint32_t offset, BeliefSnapshot candidates)
      : literal_(std::move(literal)), offset_(offset), candidates_(std::move(candidates)) {
    enumerate_annots_ = literal_.has_annots() && !annots_have_var_tail(literal_.annots());
  }

  bool next(Query& q) override {
    Bindings& env = q.env_;
    if (matcher_) {
      env.undo(matcher_mark_);
      if (matcher_->next(env)) return true;
      matcher_.reset();
    }
    while (index_ < candidates_->size()) {
      const Belief& b = *(*candidates_)[index_++];
      env.undo(base);
      const std::uint32_t clause_offset = env.allocate(b.var_count);
      if (enumerate_annots_ && !b.is_rule()) {
        if (!unify_no_annots(literal_, offset_, b.literal, clause_offset, env)) continue;
        matcher_mark_ = env.mark();
        matcher_.emplace(literal_.annots(), offset_, b.literal.annots(), clause_offset, env);
        if (matcher_->next(env)) return true;
        matcher_.reset();
        continue;
      }
      if (!unify(literal_, offset_, b.literal, clause_offset, env)) continue;
      if (b.is_rule()) q.push_goal(b.body, clause_offset);
      return true;
    }
    return false;
  }

  bool exhausted() const override { return !matcher_ && index_ >= candidates_->size(); }

 private:
  Term literal_;
  std::uint32_t offset_;
  BeliefSnapshot candidates_;
  std::size_t index_ = 0;
  bool enumerate_annots_ = false;
  std::optional<AnnotationMatcher> matcher_;
  Bindings::Mark matcher_mark_;
};

class DisjunctionAlternatives final : public Query::Alternatives {
 public:
  DisjunctionAlternatives(Term left, Term right, std::uint32_t offset)
      : left_(std::move(left)), right_(std::move(right)), offset_(offset) {}
  bool next(Query& q) override {
    q.env_.undo(base);
    if (taken_ >= 2) return false;
    q.push_goal(taken_++ == 0 ? left_ : right_, offset_);
    return true;
  }
  bool exhausted() const override { return taken_ >= 2; }

 private:
  Term left_, right_;
  std::uint32_t offset_;
  int taken_ = 0;
};

class ActionAlternatives final : public Query::Alternatives {
 public:
  explicit ActionAlternatives(std::unique_ptr<SolutionSource> source)
      : source_(std::move(source)) {}
  bool next(Query& q) override {
    q.env_.undo(base);
    if (source_->next(q.env_)) return true;
    if (auto e = source_->error()) q.error_ = *e;
    return false;
  }

 private:
  std::unique_ptr<SolutionSource> source_;
};

Query::Query(QueryHost& host, Bindings& env, const Term& formula, std::uint32_t offset,
             QueryLimits limits)
    : host_(host), env_(env), formula_(formula), offset_(offset), limits_(limits) {}

namespace {

// Releases a goal list without recursion (a long continuation's destructor would recurse
// once per goal and overflow the stack): nodes that only this list holds are freed one by one.
void release_goals(Query::GoalPtr chain) {
  while (chain && chain.use_count() == 1) {
    Query::GoalPtr next = chain->next;
    chain = std::move(next);
  }
}

// Drops the last choice point, its continuation as release_goals does.
template <class ChoicePoints>
void pop_choice(ChoicePoints& choices) {
  release_goals(std::move(choices.back().continuation));
  choices.pop_back();
}

}  // namespace

Query::~Query() {
  release_goals(std::move(continuation_));
  while (!choices_.empty()) pop_choice(choices_);
}

void Query::push_goal(const Term& formula, std::uint32_t offset) {
  const std::uint64_t depth = continuation_ ? continuation_->depth + 1 : 1;
  continuation_ = std::make_shared<const Goal>(Goal{formula, offset, continuation_, depth});
}

bool Query::fail_with(std::string message) {
  if (!error_) error_ = Error{std::move(message)};
  return false;
}

bool Query::next() {
  if (exhausted_ || error_) return false;
  if (!started_) {
    started_ = true;
    start_ = env_.mark();
    push_goal(formula_, offset_);
  } else if (!backtrack()) {
    exhausted_ = true;
    env_.undo(start_);
    return false;
  }
  if (run()) return true;
  // A choice point whose last alternative was taken is gone, so backtracking alone may
  // leave that alternative's bindings: a failed query undoes everything it bound.
  exhausted_ = true;
  env_.undo(start_);
  return false;
}

bool Query::run() {
  for (;;) {
    if (error_) return false;
    if (!continuation_) return true;
    GoalPtr goal = continuation_;
    continuation_ = goal->next;
    if (++steps_ > limits_.max_steps)
      return fail_with("query exceeded " + std::to_string(limits_.max_steps) +
                       " resolution steps (runaway recursion?)");
    if (env_.size() > limits_.max_size || choices_.size() > limits_.max_size ||
        goal->depth > limits_.max_size)
      return fail_with("query exceeded " + std::to_string(limits_.max_size) +
                       " bindings, choice points or pending goals (runaway recursion?)");
    if (!step(goal->formula, goal->offset) && !backtrack()) return false;
  }
}

bool Query::backtrack() {
  while (!choices_.empty()) {
    if (error_) return false;
    // Each alternative tried is a step too: .findall over .range(X, 1, 1000000000) ends.
    if (++steps_ > limits_.max_steps)
      return fail_with("query exceeded " + std::to_string(limits_.max_steps) +
                       " resolution steps (runaway recursion?)");
    ChoicePoint& cp = choices_.back();
    release_goals(std::exchange(continuation_, cp.continuation));
    if (cp.alternatives->next(*this)) {
      if (choices_.back().alternatives->exhausted()) pop_choice(choices_);
      return true;
    }
    env_.undo(cp.mark);
    pop_choice(choices_);
  }
  return false;
}

bool Query::push_choice(std::unique_ptr<Alternatives> alternatives) {
  const Bindings::Mark mark = env_.mark();
  alternatives->base = mark;
  choices_.push_back({mark, continuation_, std::move(alternatives)});
  if (choices_.back().alternatives->next(*this)) {
    if (choices_.back().alternatives->exhausted()) pop_choice(choices_);
    return true;
  }
  pop_choice(choices_);
  env_.undo(mark);
  return false;
}

bool Query::step(const Term& formula_in, std::uint32_t offset_in) {
  auto d = env_.deref(formula_in, offset_in);
  const Term formula = *d.term;
  const std::uint32_t offset = d.offset;
  // An unbound variable (or ~X, X[a]) as a formula: every belief and rule of the default
  // namespace that unifies, in the belief base's order (Jason's VarTerm.logicalConsequence).
  if (formula.is_var() || is_annotated_var(formula)) [[unlikely]] {
    auto all = std::make_shared<std::vector<BeliefPtr>>();
    for (BeliefPtr& b : host_.belief_base().all())
      if (literal_namespace(b->literal).atom_id() == atoms::default_ns)
        all->push_back(std::move(b));
    if (all->empty()) return false;
    return push_choice(std::make_unique<ClauseAlternatives>(formula, offset, std::move(all)));
  }
  switch (formula.kind()) {
    case TermKind::var:
      return fail_with("unbound variable " + to_string(formula) + " used as a formula");
    case TermKind::atom:
      if (formula.atom_id() == atoms::true_) return true;
      if (formula.atom_id() == atoms::false_) return false;
      return solve_literal(formula, offset);
    case TermKind::structure:
      return solve_literal(formula, offset);
    case TermKind::expr:
      return solve_expr(formula, offset);
    default:
      return fail_with("not a formula: " + to_string(formula));
  }
}

bool Query::solve_expr(const Term& expr, std::uint32_t offset) {
  const auto ops = expr.operands();
  switch (expr.op()) {
    case Op::and_:
      push_goal(ops[1], offset);
      push_goal(ops[0], offset);
      return true;
    case Op::or_:
      return push_choice(std::make_unique<DisjunctionAlternatives>(ops[0], ops[1], offset));
    case Op::not_: {
      const Bindings::Mark mark = env_.mark();
      Query inner(host_, env_, ops[0], offset, limits_);
      const bool found = inner.next();
      if (inner.error()) error_ = inner.error();
      env_.undo(mark);
      return !found && !error_;
    }
    default:
      if (is_relational(expr.op())) return solve_relation(expr, offset);
      return fail_with("an arithmetic expression is not a formula: " + to_string(expr));
  }
}

namespace {

// `Literal =.. List` as Jason 3 writes it: [Namespace, Functor, Args, Annots], or without
// the namespace when the other side is a list of three (Literal.getAsListOfTerms). A
// negated literal's functor is the negated atom (~f).
Term univ_list(const Term& literal, bool with_namespace) {
  std::vector<Term> args(literal.args().begin(), literal.args().end());
  const AtomId local = local_name(literal.functor());  // ns::b: the namespace apart
  Term functor = literal.negated() ? Term::structure(local, std::vector<Term>{}, Term(), true)
                                   : Term::atom(local);
  if (!with_namespace) return Term::list({std::move(functor), Term::list(args), literal.annots()});
  return Term::list(
      {literal_namespace(literal), std::move(functor), Term::list(args), literal.annots()});
}

// The literal a =.. list describes: [Namespace,] Functor, Args, Annots (the namespace,
// the arguments and the annotations may be left out); the functor an atom, a negated
// atom or a string (Literal.newFromListOfTerms).
std::optional<Term> literal_of_univ(const Term& list) {
  std::vector<Term> parts = list_items(list);
  std::size_t at = parts.size() == 4 ? 1 : 0;  // skip the namespace
  if (parts.size() < at + 1) return std::nullopt;
  const Term& functor = parts[at];
  AtomId name;
  bool negated = false;
  if (functor.is_atom()) {
    name = functor.atom_id();
  } else if (functor.is_string()) {
    name = intern(functor.string_value());
  } else if (functor.is_literal() && functor.negated() && functor.args().empty()) {
    name = functor.functor();
    negated = true;
  } else {
    return std::nullopt;
  }
  if (at == 1) {  // [ns, f, ...]: f in namespace ns
    if (!parts[0].is_atom()) return std::nullopt;
    name = qualified(parts[0].atom_id(), name);
  }
  std::vector<Term> args = parts.size() > at + 1 ? list_items(parts[at + 1]) : std::vector<Term>{};
  Term annots = parts.size() > at + 2 ? parts[at + 2] : Term();
  return Term::structure(name, std::move(args), std::move(annots), negated);
}

}  // namespace

bool Query::solve_relation(const Term& expr, std::uint32_t offset) {
  const Term& lhs = expr.operands()[0];
  const Term& rhs = expr.operands()[1];
  const bool eval = lhs.has_expr() || rhs.has_expr();
  switch (expr.op()) {
    case Op::unify:
      if (!eval) return unify(lhs, offset, rhs, offset, env_);
      return unify(instantiate(lhs, offset, env_), 0, instantiate(rhs, offset, env_), 0, env_);
    case Op::eq:
    case Op::ne: {
      const bool same = eval ? equal_under(instantiate(lhs, offset, env_), 0,
                                           instantiate(rhs, offset, env_), 0, env_)
                             : equal_under(lhs, offset, rhs, offset, env_);
      return expr.op() == Op::eq ? same : !same;
    }
    case Op::univ: {
      const Term left = instantiate(lhs, offset, env_);
      const Term right = instantiate(rhs, offset, env_);
      // {@l +!g : c <- b} =.. [Label, Trigger, Context, Body] (Jason's Plan terms).
      if (is_plan_term(left)) return unify(Term::list(left.args()), 0, right, 0, env_);
      if (left.is_var()) {
        std::vector<Term> parts = list_items(right);
        if (parts.size() == 4 && is_trigger_term(parts[1]))
          return unify(left, 0,
                       Term::structure(plan_term_functor(PlanForm::part), std::move(parts)), 0,
                       env_);
      }
      if (left.is_literal()) {
        Term tail;
        const bool three = right.is_cons() && list_items(right, &tail).size() == 3 && tail.is_nil();
        return unify(univ_list(left, !three), 0, right, 0, env_);
      }
      if (!left.is_var()) return false;
      const std::optional<Term> built = literal_of_univ(right);
      return built && unify(left, 0, *built, 0, env_);
    }
    default: {
      auto x = evaluate(lhs, offset, env_, host_.arith_context());
      auto y = evaluate(rhs, offset, env_, host_.arith_context());
      int c;
      if (x.ok() && y.ok()) {
        c = *x < *y ? -1 : (*x > *y ? 1 : 0);
      } else {
        c = compare_terms(resolve(lhs, offset, env_), resolve(rhs, offset, env_));
      }
      switch (expr.op()) {
        case Op::lt:
          return c < 0;
        case Op::le:
          return c <= 0;
        case Op::gt:
          return c > 0;
        case Op::ge:
          return c >= 0;
        default:
          return false;
      }
    }
  }
}

namespace {

// NS::b with a part bound or not: the beliefs of ns::b once both are known, else those of
// b in every namespace (or all, for NS::X). Nothing for a term that is not a literal.
std::optional<BeliefSnapshot> ns_candidates(const BeliefBase& beliefs, const Term& literal,
                                            std::uint32_t offset, const Bindings& env) {
  if (!is_ns_term(literal)) return std::nullopt;
  const auto ns = env.deref(literal.arg(0), offset);
  const auto inner = env.deref(literal.arg(1), offset);
  if (!inner.term->is_var() && !inner.term->is_literal()) return std::nullopt;
  if (ns.term->is_atom() && inner.term->is_literal()) {
    const Term key = in_namespace(*ns.term, *inner.term);
    const Term* first_arg = key.arity() > 0 ? env.deref(key.arg(0), inner.offset).term : nullptr;
    return beliefs.candidates(key, first_arg);
  }
  if (ns.term->is_atom())
    return beliefs.candidates_in_any_namespace(*inner.term, ns.term->atom_id());
  if (!ns.term->is_var()) return BeliefSnapshot(std::make_shared<const std::vector<BeliefPtr>>());
  return beliefs.candidates_in_any_namespace(*inner.term);
}

}  // namespace

bool Query::solve_literal(const Term& literal, std::uint32_t offset) {
  if (is_internal_action_name(literal.functor())) {
    auto source = host_.formula_action(literal, offset, env_);
    if (!source) return fail_with(source.error().message);
    return push_choice(std::make_unique<ActionAlternatives>(std::move(*source)));
  }
  if (literal.functor() == atoms::ns_functor) [[unlikely]] {
    if (auto candidates = ns_candidates(host_.belief_base(), literal, offset, env_)) {
      if ((*candidates)->empty()) return false;
      // NS bound, the literal written: the qualified literal, so that its annotations are
      // enumerated as for any literal (N::p(X)[source(A)] gives every source).
      const auto ns = env_.deref(literal.arg(0), offset);
      const auto inner = env_.deref(literal.arg(1), offset);
      if (ns.term->is_atom() && inner.term->is_literal() && inner.term->has_annots())
        return push_choice(std::make_unique<ClauseAlternatives>(
            in_namespace(*ns.term, *inner.term), inner.offset, std::move(*candidates)));
      return push_choice(
          std::make_unique<ClauseAlternatives>(literal, offset, std::move(*candidates)));
    }
  }
  const Term* first_arg = nullptr;
  if (literal.arity() > 0) first_arg = env_.deref(literal.arg(0), offset).term;
  BeliefSnapshot candidates = host_.belief_base().candidates(literal, first_arg);
  if (candidates->empty()) return false;
  return push_choice(std::make_unique<ClauseAlternatives>(literal, offset, std::move(candidates)));
}

Expected<bool> holds(QueryHost& host, Bindings& env, const Term& formula, std::uint32_t offset) {
  Query q(host, env, formula, offset);
  const bool found = q.next();
  if (q.error()) return *q.error();
  return found;
}

}  // namespace teamd
