// The types family through the real agent: each test action on a table of terms.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

// `.Action(Term)` prints "yes" or fails.
void expect_test(std::string_view action, std::string_view term, bool holds) {
  const std::string body = "." + std::string(action) + "(" + std::string(term) + "); .print(yes)";
  const std::vector<std::string> expected = {holds ? "yes" : "error ia_failed: "};
  EXPECT_EQ(run_body(body), expected) << body;
}

TEST(StdlibTypes, type_tests_follow_jasons_term_classes) {
  struct Row {
    std::string term;
    bool atom, literal, structure, list, number, ground;
  };
  const std::vector<Row> rows = {
      {"b", true, true, false, false, false, true},
      {"b(10)", false, true, true, false, false, true},
      {"~b", false, true, true, false, false, true},
      {"b[x]", false, true, true, false, false, true},
      {"a(X)", false, true, true, false, false, false},
      {"[a,b]", false, false, true, true, false, true},
      {"[]", false, false, true, true, false, true},
      {"10.5", false, false, false, false, true, true},
      {"\"home\"", false, false, false, false, false, true},
      {"X", false, false, false, false, false, false},
  };
  for (const Row& r : rows) {
    expect_test("atom", r.term, r.atom);
    expect_test("literal", r.term, r.literal);
    expect_test("structure", r.term, r.structure);
    expect_test("list", r.term, r.list);
    expect_test("number", r.term, r.number);
    expect_test("ground", r.term, r.ground);
  }
}

TEST(StdlibTypes, type_names_and_copy_term) {
  EXPECT_EQ(mismatched_cases({
                {R"(.findall(T, .type(b, T), L); .print(L))", {"[atom,literal,ground]"}},
                {R"(.findall(T, .type([a], T), L); .print(L))", {"[list,structure,ground]"}},
                {R"(.findall(T, .type(f(X), T), L); .print(L))", {"[literal,structure]"}},
                {R"(.findall(T, .type(X, T), L); .print(L))", {"[free]"}},
                {R"(.type("s", string); .type(1, number); .print(yes))", {"yes"}},
                {R"(.type(b(10), string))", {"error ia_failed: "}},
                {R"(.copy_term(f(X,Y,X), C); C = f(1,2,Z); .print(Z, " ", X))", {"1 X<no-value>"}},
                {R"(.copy_term(1, C))", {"error unknown: "}},
                {R"(X = 1; .rename_apart(f(X,X), f(A,B)); A = 2; .print(B))", {"2"}},
                {R"(X = g(Y); .rename_apart(X, g(Z)); Y = 1; .ground(Z))", {"error ia_failed: "}},
                {R"(.internal_action(.print(a)); .internal_action(lib.act); .print(yes))", {"yes"}},
                {R"(.internal_action(print(a)))", {"error ia_failed: "}},
            }),
            "");
}

}  // namespace
}  // namespace teamd::testing
