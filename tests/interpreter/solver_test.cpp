// Unification, the belief base and the query machine on hand-built terms.
#include "logic/solver.h"

#include <gtest/gtest.h>

#include "logic/unify.h"
#include "term_builders.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

using testing::a;
using testing::num;
using testing::op;
using testing::s;
using testing::v;

class Host : public QueryHost {
 public:
  BeliefBase bb;
  const BeliefBase& belief_base() const override { return bb; }
  Expected<std::unique_ptr<SolutionSource>> formula_action(const Term&, std::uint32_t,
                                                           Bindings&) override {
    return Error{"no internal actions here"};
  }
  ArithContext* arith_context() override { return nullptr; }
};

std::vector<std::string> solutions(Host& host, const Term& formula, std::uint32_t vars,
                                   const Term& report) {
  Bindings env;
  env.allocate(vars);
  Query q(host, env, formula, 0);
  std::vector<std::string> out;
  while (q.next()) out.push_back(to_string(resolve(report, 0, env)));
  EXPECT_FALSE(q.error()) << q.error()->message;
  return out;
}

TEST(Unify, BindsVariablesBothWaysAndUndoesOnFailure) {
  Bindings env;
  env.allocate(2);
  EXPECT_TRUE(unify(s("f", {v(0, "X"), s("g", {a("b")})}), 0, s("f", {num(1), s("g", {v(1, "Y")})}),
                    0, env));
  EXPECT_EQ(to_string(resolve(v(0, "X"), 0, env)), "1");
  EXPECT_EQ(to_string(resolve(v(1, "Y"), 0, env)), "b");
  Bindings env2;
  env2.allocate(1);
  EXPECT_FALSE(unify(s("f", {v(0, "X"), a("a")}), 0, s("f", {num(1), a("b")}), 0, env2));
  EXPECT_FALSE(env2.is_bound(0));
}

TEST(Unify, PatternAnnotationsMustBeASubsetOfTheTarget) {
  Bindings env;
  Term ann_ab = Term::list({a("a"), a("b")});
  EXPECT_TRUE(unify(s("p", {}, Term::list({a("a")})), 0, s("p", {}, ann_ab), 0, env));
  EXPECT_FALSE(unify(s("p", {}, ann_ab), 0, s("p", {}, Term::list({a("a")})), 0, env));
  EXPECT_TRUE(unify(a("p"), 0, s("p", {}, ann_ab), 0, env));
}

TEST(Unify, ListsWithTails) {
  Bindings env;
  env.allocate(2);
  Term pattern = Term::list({v(0, "H")}, v(1, "T"));
  EXPECT_TRUE(unify(pattern, 0, Term::list({num(1), num(2), num(3)}), 0, env));
  EXPECT_EQ(to_string(resolve(v(1, "T"), 0, env)), "[2,3]");
}

TEST(Unify, StrongNegationMustMatch) {
  Bindings env;
  EXPECT_FALSE(unify(Term::structure(intern("rain"), std::vector<Term>{}, Term(), true), 0,
                     a("rain"), 0, env));
}

TEST(Solver, RulesBacktrackOverAllSolutionsInOrder) {
  Host host;
  host.bb.add(s("parent", {a("tom"), a("bob")}), BeliefBase::Where::back);
  host.bb.add(s("parent", {a("bob"), a("ann")}), BeliefBase::Where::back);
  host.bb.add(s("parent", {a("bob"), a("pat")}), BeliefBase::Where::back);
  // ancestor(X,Y) :- parent(X,Y).  ancestor(X,Y) :- parent(X,Z) & ancestor(Z,Y).
  host.bb.add_rule(
      {s("ancestor", {v(0, "X"), v(1, "Y")}), s("parent", {v(0, "X"), v(1, "Y")}), 2, {}});
  host.bb.add_rule(
      {s("ancestor", {v(0, "X"), v(1, "Y")}),
       op(Op::and_, s("parent", {v(0, "X"), v(2, "Z")}), s("ancestor", {v(2, "Z"), v(1, "Y")})),
       3,
       {}});
  auto got = solutions(host, s("ancestor", {a("tom"), v(0, "A")}), 1, v(0, "A"));
  EXPECT_EQ(got, (std::vector<std::string>{"bob", "ann", "pat"}));
}

TEST(Solver, NegationAsFailureAndArithmetic) {
  Host host;
  host.bb.add(s("item", {a("a"), num(3)}), BeliefBase::Where::back);
  host.bb.add(s("item", {a("b"), num(1)}), BeliefBase::Where::back);
  // item(X,N) & not (item(_,M) & M > N)
  Term f = op(Op::and_, s("item", {v(0, "X"), v(1, "N")}),
              Term::expr(Op::not_, {op(Op::and_, s("item", {v(2, "_"), v(3, "M")}),
                                       op(Op::gt, v(3, "M"), v(1, "N")))}));
  EXPECT_EQ(solutions(host, f, 4, v(0, "X")), std::vector<std::string>{"a"});
  Term g = op(Op::and_, op(Op::unify, v(0, "X"), num(5)),
              op(Op::unify, v(1, "Y"), op(Op::add, op(Op::mul, v(0, "X"), v(0, "X")), num(1))));
  EXPECT_EQ(solutions(host, g, 2, v(1, "Y")), std::vector<std::string>{"26"});
}

TEST(Solver, QueriesBacktrackOverAnnotations) {
  Host host;
  host.bb.add(s("b", {num(1)}, Term::list({a("a1"), a("a2"), s("source", {a("self")})})));
  auto got = solutions(host, s("b", {num(1)}, Term::list({v(0, "A")})), 1, v(0, "A"));
  EXPECT_EQ(got, (std::vector<std::string>{"a1", "a2", "source(self)"}));
}

TEST(Solver, DeepRecursionUsesNoCStack) {
  Host host;
  // count(N) :- N > 0 & count(N-1).  count(0).
  host.bb.add(s("count", {num(0)}), BeliefBase::Where::back);
  host.bb.add_rule(
      {s("count", {v(0, "N")}),
       op(Op::and_, op(Op::gt, v(0, "N"), num(0)), s("count", {op(Op::sub, v(0, "N"), num(1))})),
       1,
       {}});
  Bindings env;
  EXPECT_TRUE(*holds(host, env, s("count", {num(200000)}), 0));
}

TEST(Solver, RunawayRecursionIsAnError) {
  Host host;
  host.bb.add_rule({a("p"), a("p"), 0, {}});
  Bindings env;
  Query q(host, env, a("p"), 0, QueryLimits{100000});
  EXPECT_FALSE(q.next());
  ASSERT_TRUE(q.error());
  EXPECT_NE(q.error()->message.find("resolution steps"), std::string::npos);
}

TEST(BeliefBase, MergesAnnotationsAndDropsBeliefsWithoutSource) {
  BeliefBase bb;
  Term self = s("source", {a("self")});
  auto first = bb.add(s("b", {num(1)}, Term::list({a("a1"), self})));
  ASSERT_TRUE(first);
  auto delta = bb.add(s("b", {num(1)}, Term::list({a("a2"), self})));
  ASSERT_TRUE(delta);
  EXPECT_EQ(to_string(*delta), "b(1)[a2]");
  EXPECT_FALSE(bb.add(s("b", {num(1)}, Term::list({a("a2")}))));
  EXPECT_EQ(bb.size(), 1u);
  auto removed = bb.remove(s("b", {num(1)}, Term::list({a("a1"), self})));
  ASSERT_TRUE(removed);
  EXPECT_EQ(bb.size(), 0u);
}

TEST(BeliefBase, NewBeliefsGoFirstUnlessAskedOtherwise) {
  Host host;
  host.bb.add(s("seen", {a("a")}));
  host.bb.add(s("seen", {a("b")}));
  host.bb.add(s("seen", {a("z")}), BeliefBase::Where::back);
  EXPECT_EQ(solutions(host, s("seen", {v(0, "X")}), 1, v(0, "X")),
            (std::vector<std::string>{"b", "a", "z"}));
}

// A key with many beliefs is indexed by the first argument: look-ups with a bound first
// argument must see exactly what a scan would, in the same order, through every change.
TEST(BeliefBase, FirstArgumentIndexKeepsOrderAndFollowsChanges) {
  Host host;
  Term self = Term::list({s("source", {a("self")})});
  for (int i = 0; i < 40; ++i)
    host.bb.add(s("p", {num(i % 4), num(i)}, self), BeliefBase::Where::back);
  const Term query = s("p", {num(2), v(0, "X")});
  EXPECT_EQ(solutions(host, query, 1, v(0, "X")),
            (std::vector<std::string>{"2", "6", "10", "14", "18", "22", "26", "30", "34", "38"}));
  // Changes after the index is built: front, back, removal, and a merge of annotations.
  host.bb.add(s("p", {num(2), num(100)}, self));
  host.bb.add(s("p", {num(2), num(101)}, self), BeliefBase::Where::back);
  ASSERT_TRUE(host.bb.remove(s("p", {num(2), num(6)}, self)));
  host.bb.add(s("p", {num(2), num(10)}, Term::list({a("extra")})));
  EXPECT_EQ(solutions(host, query, 1, v(0, "X")),
            (std::vector<std::string>{"100", "2", "10", "14", "18", "22", "26", "30", "34", "38",
                                      "101"}));
  EXPECT_EQ(solutions(host, s("p", {num(2), num(10)}, Term::list({a("extra")})), 0, a("yes")),
            (std::vector<std::string>{"yes"}));
  // -0 is 0, a bound variable narrows as its value does, an unbound one scans everything.
  EXPECT_EQ(solutions(host, s("p", {num(-0.0), num(4)}), 0, a("yes")),
            (std::vector<std::string>{"yes"}));
  EXPECT_EQ(
      solutions(host,
                op(Op::and_, op(Op::unify, v(0, "K"), num(3)), s("p", {v(0, "K"), v(1, "X")})), 2,
                v(1, "X"))
          .size(),
      10u);
  EXPECT_EQ(solutions(host, s("p", {v(0, "K"), v(1, "X")}), 2, v(1, "X")).size(), 41u);
  EXPECT_TRUE(solutions(host, s("p", {num(7), v(0, "X")}), 1, v(0, "X")).empty());
}

TEST(BeliefBase, FirstArgumentIndexMatchesAtomsWithAnnotatedAtomsAndRules) {
  Host host;
  Term self = Term::list({s("source", {a("self")})});
  for (int i = 0; i < 20; ++i)
    host.bb.add(s("q", {s("k", {}, Term::list({num(i)})), num(i)}, self));
  // The atom k unifies with k[0], k[1] ...: all twenty, newest first.
  EXPECT_EQ(solutions(host, s("q", {a("k"), v(0, "X")}), 1, v(0, "X")).size(), 20u);
  // A rule whose head's first argument is a variable matches every first argument.
  for (int i = 0; i < 20; ++i) host.bb.add(s("r", {num(i)}, self), BeliefBase::Where::back);
  Clause rule;
  rule.head = s("r", {v(0, "X")});
  rule.body = op(Op::eq, v(0, "X"), num(5));
  rule.var_count = 1;
  host.bb.add_rule(rule);
  EXPECT_EQ(solutions(host, s("r", {num(5)}), 0, a("yes")),
            (std::vector<std::string>{"yes", "yes"}));
}

}  // namespace
}  // namespace teamd
