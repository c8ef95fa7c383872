// The output family through the real agent, and Java's String.format subset directly.
#include "stdlib/output/java_format.h"
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

TEST(StdlibOutput, print_joins_arguments_with_strings_raw_and_free_variables_marked) {
  EXPECT_EQ(mismatched_cases({
                {R"(.print("a", 1, " ", f("s"), X))", {R"(a1 f("s")X<no-value>)"}},
                {R"(.println(1.5, [1,"x"], 2/4))", {R"(1.5[1,"x"]0.5)"}},
                {R"(.print)", {""}},
                {R"(.print("one"); .print("two"))", {"one", "two"}},
            }),
            "");
}

TEST(StdlibOutput, printf_follows_java_format) {
  EXPECT_EQ(mismatched_cases({
                {R"(.printf("%s-%5.2f|%-4s|", a, 3.14159, "b"))", {"a- 3.14|b   |"}},
                {R"(.printf("%.0f items, %s", 3, 3))", {"3 items, 3.0"}},
                {R"(.printf("%d", 3))", {"error unknown: "}},
            }),
            "");
}

TEST(StdlibOutput, puts_interpolates_plan_variables) {
  EXPECT_EQ(mismatched_cases({
                {R"(X = 5; .puts("v=#{X} #{Y} #{a}"))", {"v=5 Y a"}},
                {R"(X = "s"; .puts("v=#{X}", S); .print(S, "!"))", {"v=s!"}},
            }),
            "");
}

TEST(StdlibOutput, log_prints_info_and_above_only) {
  EXPECT_EQ(mismatched_cases({
                {R"(.log(info, "a", 1); .log(fine, "hidden"); .log(warning, w))", {"a1", "w"}},
            }),
            "");
}

TEST(JavaFormat, conversions_as_java_prints_them) {
  struct Row {
    std::string format;
    std::vector<Term> args;
    std::string expected;
  };
  const std::vector<Row> rows = {
      {"%.1f", {Term::number(0.25)}, "0.3"},  // Java rounds HALF_UP
      {"%08.2f", {Term::number(-3.14159)}, "-0003.14"},
      {"%,.2f", {Term::number(1234567.891)}, "1,234,567.89"},
      {"%s %s %s", {Term::number(2), Term::number(0.5), Term::number(1e7)}, "2.0 0.5 1.0E7"},
      {"%S|%5s|%-5s|%.2s",
       {Term::atom("ab"), Term::string("x"), Term::string("y"), Term::string("xyz")},
       "AB|    x|y    |xy"},
      {"%s", {Term::list({Term::number(1), Term::string("s"), Term::atom("a")})}, "[1, s, a]"},
      {"%b %b", {Term::atom("false"), Term::atom("x")}, "false true"},
      {"100%% %n", {}, "100% \n"},
      {"%2$s %1$s", {Term::atom("a"), Term::atom("b")}, "b a"},
      {"%.3e", {Term::number(12345.678)}, "1.235e+04"},
  };
  for (const Row& row : rows) {
    auto text = stdlib::java_format(row.format, row.args);
    ASSERT_TRUE(text.ok()) << row.format << ": " << text.error().message;
    EXPECT_EQ(*text, row.expected) << row.format;
  }
  EXPECT_FALSE(stdlib::java_format("%d", std::vector<Term>{Term::number(1)}).ok());
  EXPECT_FALSE(stdlib::java_format("%s %s", std::vector<Term>{Term::number(1)}).ok());
  EXPECT_FALSE(stdlib::java_format("%q", std::vector<Term>{}).ok());
}

}  // namespace
}  // namespace teamd::testing
