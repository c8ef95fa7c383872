// The belief base's additions and removals on keys large enough to be indexed by the
// first argument: they must do exactly what a scan of every belief does (Jason's order,
// annotation merging, one source removed of several), checked against a plain model.
#include "logic/belief_base.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "terms/term_print.h"

namespace teamd {
namespace {

Term a(std::string_view n) { return Term::atom(n); }
Term v(std::uint32_t i, std::string_view n) { return Term::var(i, intern(n)); }
Term s(std::string_view f, std::vector<Term> args, Term annots = Term()) {
  return Term::structure(intern(f), std::move(args), std::move(annots));
}
Term num(double d) { return Term::number(d); }
Term src(std::string_view who) { return s("source", {a(who)}); }
Term msg(int k, std::vector<Term> annots) { return s("msg", {num(k)}, Term::list(annots)); }

// The key's beliefs as text, in the order a query sees them.
std::vector<std::string> listing(const BeliefBase& bb, const Term& key_literal) {
  std::vector<std::string> out;
  for (const BeliefPtr& b : *bb.candidates(key_literal)) out.push_back(to_string(b->literal));
  return out;
}

TEST(BeliefBaseIndex, RemovesOneSourceOfSeveralAndKeepsTheOthers) {
  BeliefBase bb;
  for (int k = 0; k < 50; ++k)
    for (const char* who : {"s1", "s2", "s3"}) bb.add(msg(k, {src(who)}), BeliefBase::Where::back);
  ASSERT_EQ(bb.size(), 50u);
  const auto before = listing(bb, msg(0, {}));

  auto removed = bb.remove(msg(7, {src("s2")}));
  ASSERT_TRUE(removed);
  EXPECT_EQ(to_string(*removed), "msg(7)[source(s2)]");
  EXPECT_EQ(bb.size(), 50u);
  auto after = listing(bb, msg(0, {}));
  ASSERT_EQ(after.size(), before.size());
  EXPECT_EQ(after[7], "msg(7)[source(s1),source(s3)]");
  after[7] = before[7];
  EXPECT_EQ(after, before);  // nothing else changed, nothing moved

  // The source is gone: removing it again removes nothing; the last source deletes it.
  EXPECT_FALSE(bb.remove(msg(7, {src("s2")})));
  ASSERT_TRUE(bb.remove(msg(7, {src("s1")})));
  EXPECT_EQ(bb.size(), 50u);
  removed = bb.remove(msg(7, {src("s3")}));
  ASSERT_TRUE(removed);
  EXPECT_EQ(to_string(*removed), "msg(7)[source(s3)]");
  EXPECT_EQ(bb.size(), 49u);
  EXPECT_TRUE(bb.candidates(msg(0, {}), &msg(7, {}).arg(0))->empty());
  EXPECT_EQ(bb.candidates(msg(0, {}), &msg(8, {}).arg(0))->size(), 1u);
  // A key that is not there, and an annotation the belief does not have.
  EXPECT_FALSE(bb.remove(msg(99, {src("s1")})));
  EXPECT_FALSE(bb.remove(msg(8, {src("nobody")})));
  EXPECT_EQ(bb.size(), 49u);
}

TEST(BeliefBaseIndex, RemovesTheFirstMatchInJasonsOrderAmongOneFirstArgument) {
  BeliefBase bb;
  const Term self = Term::list({src("self")});
  // p(0, i) and p(1, i) interleaved, newest first: p(1, 39), p(0, 38), ... p(0, 0).
  for (int i = 0; i < 40; ++i) bb.add(s("p", {num(i % 2), num(i)}, self));
  std::vector<std::string> order;
  while (auto removed = bb.remove(s("p", {num(1), v(0, "X")}, self)))
    order.push_back(to_string(*removed));
  ASSERT_EQ(order.size(), 20u);
  EXPECT_EQ(order.front(), "p(1,39)[source(self)]");
  EXPECT_EQ(order[1], "p(1,37)[source(self)]");
  EXPECT_EQ(order.back(), "p(1,1)[source(self)]");
  EXPECT_EQ(bb.size(), 20u);
  // A variable first argument scans everything: the newest belief left goes first.
  auto removed = bb.remove(s("p", {v(0, "K"), v(1, "X")}, self));
  ASSERT_TRUE(removed);
  EXPECT_EQ(to_string(*removed), "p(0,38)[source(self)]");
  EXPECT_EQ(listing(bb, s("p", {a("x"), a("y")})).front(), "p(0,36)[source(self)]");
}

TEST(BeliefBaseIndex, AddMergesIntoTheIndexedBeliefWithoutDuplicating) {
  BeliefBase bb;
  for (int k = 0; k < 30; ++k) bb.add(msg(k, {src("s1")}));
  auto delta = bb.add(msg(12, {src("s2"), a("extra")}));
  ASSERT_TRUE(delta);
  EXPECT_EQ(to_string(*delta), "msg(12)[extra,source(s2)]");
  EXPECT_FALSE(bb.add(msg(12, {src("s1")})));
  EXPECT_EQ(bb.size(), 30u);
  const auto bucket = bb.candidates(msg(0, {}), &msg(12, {}).arg(0));
  ASSERT_EQ(bucket->size(), 1u);
  EXPECT_EQ(to_string((*bucket)[0]->literal), "msg(12)[extra,source(s1),source(s2)]");
  // Removing a source that the belief keeps others of leaves the rest sorted.
  ASSERT_TRUE(bb.remove(msg(12, {src("s1")})));
  EXPECT_EQ(to_string((*bb.candidates(msg(0, {}), &msg(12, {}).arg(0)))[0]->literal),
            "msg(12)[extra,source(s2)]");
}

TEST(BeliefBaseIndex, ASnapshotTakenBeforeARemovalStillHoldsWhatItHeld) {
  BeliefBase bb;
  for (int k = 0; k < 20; ++k) bb.add(msg(k, {src("s1"), src("s2")}));
  const auto all = bb.candidates(msg(0, {}));
  const auto bucket = bb.candidates(msg(0, {}), &msg(3, {}).arg(0));
  ASSERT_TRUE(bb.remove(msg(3, {src("s1")})));
  ASSERT_TRUE(bb.remove(msg(4, {src("s1"), src("s2")})));
  EXPECT_EQ(all->size(), 20u);
  ASSERT_EQ(bucket->size(), 1u);
  EXPECT_EQ(to_string((*bucket)[0]->literal), "msg(3)[source(s1),source(s2)]");
  EXPECT_EQ(bb.candidates(msg(0, {}))->size(), 19u);
}

TEST(BeliefBaseIndex, FirstArgumentsThatCannotBeHashedTurnTheIndexOffAndBackOn) {
  BeliefBase bb;
  const Term self = Term::list({src("self")});
  for (int i = 0; i < 20; ++i) bb.add(s("q", {num(i)}, self), BeliefBase::Where::back);
  const Term list_arg = Term::list({num(1), num(2)});
  bb.add(s("q", {list_arg}, self));  // a list first argument: no index while it is there
  EXPECT_EQ(bb.candidates(s("q", {num(0)}), &list_arg)->size(), 21u);
  ASSERT_TRUE(bb.remove(s("q", {num(5)}, self)));
  ASSERT_TRUE(bb.remove(s("q", {Term::list({v(0, "H")}, v(1, "T"))}, self)));
  const Term five = num(6);
  EXPECT_EQ(bb.candidates(s("q", {num(0)}), &five)->size(), 1u);  // indexed again
  EXPECT_EQ(bb.size(), 19u);
}

// A model of one key: literals p(F, S) in Jason's order, each with its set of sources.
struct ModelBelief {
  int first;
  int second;
  std::set<std::string> sources;
};

std::string model_text(const ModelBelief& m) {
  std::string text = "p(" + std::to_string(m.first) + "," + std::to_string(m.second) + ")[";
  bool comma = false;
  for (const auto& who : m.sources) {
    text += std::string(comma ? "," : "") + "source(" + who + ")";
    comma = true;
  }
  return text + "]";
}

TEST(BeliefBaseIndex, RandomAddsAndRemovesMatchAPlainModel) {
  BeliefBase bb;
  std::vector<ModelBelief> model;
  std::mt19937 rng(20261214);
  const std::vector<std::string> sources = {"s1", "s2", "s3"};
  for (int step = 0; step < 4000; ++step) {
    const int first = static_cast<int>(rng() % 6);
    const int second = static_cast<int>(rng() % 12);
    const std::string who = sources[rng() % sources.size()];
    const Term literal = s("p", {num(first), num(second)}, Term::list({src(who)}));
    auto found = std::find_if(model.begin(), model.end(), [&](const ModelBelief& m) {
      return m.first == first && m.second == second;
    });
    switch (rng() % 5) {
      case 0:
      case 1: {  // +p(F,S)[source(who)] or +>p(...)
        const bool front = rng() % 2 == 0;
        const bool changed =
            bb.add(literal, front ? BeliefBase::Where::front : BeliefBase::Where::back).has_value();
        if (found != model.end()) {
          EXPECT_EQ(changed, found->sources.insert(who).second);
        } else {
          EXPECT_TRUE(changed);
          ModelBelief m{first, second, {who}};
          if (front) {
            model.insert(model.begin(), m);
          } else {
            model.push_back(m);
          }
        }
        break;
      }
      case 2:
      case 3: {  // -p(F,S)[source(who)]
        const bool removed = bb.remove(literal).has_value();
        const bool expected = found != model.end() && found->sources.erase(who) == 1;
        EXPECT_EQ(removed, expected);
        if (expected && found->sources.empty()) model.erase(found);
        break;
      }
      default: {  // -p(F,_)[source(who)]: the first in order with that source
        const Term pattern = s("p", {num(first), v(0, "X")}, Term::list({src(who)}));
        auto removed = bb.remove(pattern);
        auto first_match = std::find_if(model.begin(), model.end(), [&](const ModelBelief& m) {
          return m.first == first && m.sources.count(who) == 1;
        });
        ASSERT_EQ(removed.has_value(), first_match != model.end()) << "step " << step;
        if (removed) {
          EXPECT_EQ(to_string(*removed), "p(" + std::to_string(first) + "," +
                                             std::to_string(first_match->second) + ")[source(" +
                                             who + ")]");
          first_match->sources.erase(who);
          if (first_match->sources.empty()) model.erase(first_match);
        }
      }
    }
    if (step % 50 == 0 || step == 3999) {
      std::vector<std::string> expected;
      for (const auto& m : model) expected.push_back(model_text(m));
      ASSERT_EQ(listing(bb, s("p", {a("x"), a("y")})), expected) << "step " << step;
      ASSERT_EQ(bb.size(), model.size());
      // Once the key is indexed (16 beliefs), a first argument's candidates are that
      // slice of the whole, in the same order; below, they are the whole.
      for (int f = 0; f < 6; ++f) {
        std::vector<std::string> slice;
        for (const auto& m : model)
          if (m.first == f) slice.push_back(model_text(m));
        const Term key = num(f);
        std::vector<std::string> got;
        for (const BeliefPtr& b : *bb.candidates(s("p", {a("x"), a("y")}), &key))
          got.push_back(to_string(b->literal));
        ASSERT_EQ(got, model.size() >= 16 ? slice : expected) << "step " << step << " first " << f;
      }
    }
  }
  EXPECT_GT(model.size(), 16u);  // the key was large enough to be indexed
}

// Jason renames a belief's free variables apart when it adds it: a literal with free
// variables never merges with a belief there is (two +b(X, 1) are two beliefs); a ground
// one merges its annotations.
TEST(BeliefBase, ALiteralWithFreeVariablesIsAlwaysANewBelief) {
  BeliefBase bb;
  const Term open = s("b", {v(0, "X"), num(1)}, Term::list({src("self")}));
  EXPECT_TRUE(bb.add(open));
  EXPECT_TRUE(bb.add(open));
  EXPECT_EQ(bb.size(), 2u);
  const Term ground = s("k", {num(1)}, Term::list({src("self")}));
  EXPECT_TRUE(bb.add(ground));
  EXPECT_FALSE(bb.add(ground));  // nothing new
  EXPECT_TRUE(bb.add(s("k", {num(1)}, Term::list({src("bob")}))));
  EXPECT_EQ(bb.size(), 3u);
  EXPECT_EQ(listing(bb, s("k", {num(1)})),
            (std::vector<std::string>{"k(1)[source(bob),source(self)]"}));
}

}  // namespace
}  // namespace teamd
