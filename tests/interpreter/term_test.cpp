// Terms: construction, sharing, order and Jason's printing.
#include "terms/term.h"

#include <gtest/gtest.h>

#include "term_builders.h"
#include "terms/term_order.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

using testing::a;
using testing::num;

TEST(Term, AtomsAreInternedOnceAndComparedById) {
  EXPECT_EQ(intern("foo"), intern("foo"));
  EXPECT_NE(intern("foo"), intern("bar"));
  EXPECT_EQ(atom_name(atoms::source), "source");
  EXPECT_TRUE(a("x").same_as(a("x")));
}

TEST(Term, StructureWithNothingIsAnAtom) {
  EXPECT_TRUE(Term::structure(intern("p"), {}).is_atom());
  EXPECT_TRUE(Term::structure(intern("p"), std::vector<Term>{}, Term(), true).is_structure());
}

TEST(Term, PrintsLikeJason) {
  Term annots = Term::list({Term::structure(atoms::source, {Term::atom(atoms::self)})});
  Term t = Term::structure(
      intern("f"), {a("a"), Term::string("s"), num(2.5), Term::list({num(1), num(2)})}, annots);
  EXPECT_EQ(to_string(t), "f(a,\"s\",2.5,[1,2])[source(self)]");
  EXPECT_EQ(to_string(Term::structure(intern("rain"), std::vector<Term>{}, Term(), true)), "~rain");
  EXPECT_EQ(to_string(Term::list({a("a")}, Term::var(0, intern("T")))), "[a|T]");
  EXPECT_EQ(to_string(Term::nil()), "[]");
  EXPECT_EQ(to_display_string(Term::string("hi")), "hi");
}

TEST(Term, NumbersPrintAsJavaDoubleToStringOrAsLongs) {
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(-2.0), "-2");
  EXPECT_EQ(format_number(3.5), "3.5");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_number(1e12), "1000000000000");
  EXPECT_EQ(format_number(5e-4), "5.0E-4");
  EXPECT_EQ(format_number(0.001), "0.001");
  EXPECT_EQ(format_number(12345678.5), "1.23456785E7");
  EXPECT_EQ(format_number(1e20), "1.0E20");
  EXPECT_EQ(format_number(0.9), "0.9");
}

TEST(Term, StandardOrderPutsNumbersStringsAtomsStructures) {
  EXPECT_LT(compare_terms(num(3), Term::string("s")), 0);
  EXPECT_LT(compare_terms(Term::string("s"), a("a")), 0);
  EXPECT_LT(compare_terms(a("b"), Term::structure(intern("f"), {num(1)})), 0);
  EXPECT_LT(compare_terms(a("a"), a("b")), 0);
  EXPECT_EQ(compare_terms(num(1), num(1.0)), 0);
}

TEST(Term, AnnotationsStaySortedWithoutDuplicates) {
  Term annots = add_annot(Term::nil(), a("a2"));
  annots = add_annot(annots, a("a1"));
  annots = add_annot(annots, a("a2"));
  EXPECT_EQ(to_string(annots), "[a1,a2]");
}

TEST(Term, EqualityIgnoresAnnotationOrderButNotContent) {
  Term x = Term::structure(intern("p"), {num(1)}, Term::list({a("a"), a("b")}));
  Term y = Term::structure(intern("p"), {num(1)}, Term::list({a("a"), a("b")}));
  Term z = Term::structure(intern("p"), {num(1)}, Term::list({a("a")}));
  EXPECT_TRUE(equal_terms(x, y));
  EXPECT_FALSE(equal_terms(x, z));
  EXPECT_EQ(hash_term(x), hash_term(z));
}

TEST(Term, CopiesShareNodesAndReleaseThem) {
  Term big = Term::structure(intern("g"), {a("x")});
  Term copy = big;
  EXPECT_TRUE(copy.same_as(big));
  big = Term::nil();
  EXPECT_EQ(to_string(copy), "g(x)");
}

TEST(Term, LongListsAreComparedWithoutDeepRecursion) {
  std::vector<Term> items(200000, num(1));
  Term l1 = Term::list(items), l2 = Term::list(items);
  EXPECT_TRUE(equal_terms(l1, l2));
  EXPECT_EQ(compare_terms(l1, l2), 0);
}

}  // namespace
}  // namespace teamd

namespace teamd {
namespace {

TEST(Term, AMillionElementListIsFreedWithoutDeepRecursion) {
  Term list;
  for (int i = 0; i < 1000000; ++i) list = Term::cons(Term::number(i), list);
  EXPECT_TRUE(list.is_cons());
  list = Term();  // must not overflow the stack
  EXPECT_TRUE(list.is_nil());
}

}  // namespace
}  // namespace teamd
