// Arithmetic evaluation against the results Jason 3.x (Java) gives: parsed expressions, evaluated.
#include "logic/arith.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Expected<double> eval_text(const std::string& text) {
  auto parsed = parse_term(text);
  EXPECT_TRUE(parsed.ok()) << text;
  Bindings env;
  return evaluate(*parsed.value, 0, env);
}

double value_of(const std::string& text) {
  auto result = eval_text(text);
  EXPECT_TRUE(result) << text << ": " << (result ? "" : result.error().message);
  return result ? *result : std::nan("");
}

TEST(Arith, DivisionIsExactAndDivTruncatesTowardZero) {
  EXPECT_EQ(value_of("5 / 2"), 2.5);
  EXPECT_EQ(value_of("7 div 2"), 3);
  EXPECT_EQ(value_of("-7 div 2"), -3);
  EXPECT_EQ(value_of("7 div -2"), -3);
  EXPECT_EQ(value_of("7.9 div 2.9"), 3);  // both operands truncated first: 7 / 2
}

TEST(Arith, DivSaturatesLikeJavasIntCast) {
  EXPECT_EQ(value_of("10000000000 div 1"), 2147483647);
  EXPECT_EQ(value_of("-10000000000 div 1"), -2147483648.0);
  EXPECT_EQ(value_of("-10000000000 div -1"), -2147483648.0);  // Java's int overflow wraps
}

TEST(Arith, DivByZeroIsAnError) {
  auto result = eval_text("1 div 0");
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("division by zero"), std::string::npos);
  EXPECT_FALSE(eval_text("1 div 0.5"));  // 0.5 truncates to 0
}

TEST(Arith, ModIsJavasDoubleRemainder) {
  EXPECT_EQ(value_of("7 mod 3"), 1);
  EXPECT_EQ(value_of("-7 mod 3"), -1);
  EXPECT_EQ(value_of("-7 mod 2"), -1);
  EXPECT_EQ(value_of("7 mod -2"), 1);
  EXPECT_EQ(value_of("7.5 mod 2"), 1.5);
  EXPECT_TRUE(std::isnan(value_of("1 mod 0")));
}

TEST(Arith, PowerAndFunctions) {
  EXPECT_EQ(value_of("2 ** 3"), 8);
  EXPECT_EQ(value_of("2 ** -1"), 0.5);
  EXPECT_EQ(value_of("math.round(2.5)"), 3);
  EXPECT_EQ(value_of("math.round(-2.5)"), -2);
  EXPECT_EQ(value_of("math.abs(-3) + math.max(1, 4)"), 7);
}

TEST(Arith, EveryMathFunctionAsJavasMath) {
  EXPECT_EQ(value_of("math.sqrt(16)"), 4);
  EXPECT_EQ(value_of("math.floor(-2.5)"), -3);
  EXPECT_EQ(value_of("math.ceil(2.1)"), 3);
  EXPECT_EQ(value_of("math.min(2, -1)"), -1);
  EXPECT_EQ(value_of("math.pow(2, 10)"), 1024);
  EXPECT_DOUBLE_EQ(value_of("math.e"), std::exp(1.0));
  EXPECT_DOUBLE_EQ(value_of("math.pi"), M_PI);
  EXPECT_DOUBLE_EQ(value_of("math.exp(1)"), std::exp(1.0));
  EXPECT_DOUBLE_EQ(value_of("math.log(math.e)"), 1);
  EXPECT_DOUBLE_EQ(value_of("math.sin(math.pi / 2)"), 1);
  EXPECT_DOUBLE_EQ(value_of("math.cos(0)"), 1);
  EXPECT_DOUBLE_EQ(value_of("math.tan(0)"), 0);
  EXPECT_DOUBLE_EQ(value_of("math.asin(1)"), M_PI / 2);
  EXPECT_DOUBLE_EQ(value_of("math.acos(1)"), 0);
  EXPECT_DOUBLE_EQ(value_of("math.atan(1)"), M_PI / 4);
  EXPECT_TRUE(std::isnan(value_of("math.sqrt(-1)")));
}

TEST(Arith, ListStatistics) {
  EXPECT_EQ(value_of("math.sum([1, 2, 3.5])"), 6.5);
  EXPECT_EQ(value_of("math.average([1, 2, 3, 6])"), 3);
  EXPECT_EQ(value_of("math.median([5, 1, 3])"), 3);
  EXPECT_EQ(value_of("math.median([4, 1, 3, 2])"), 2.5);
  EXPECT_DOUBLE_EQ(value_of("math.std_dev([2, 4, 4, 4, 5, 5, 7, 9])"), std::sqrt(32.0 / 7.0));
  EXPECT_EQ(value_of(".length([a, b, c])"), 3);
  // As Jason's: the list functions skip what is not a number; median and mean fail.
  EXPECT_EQ(value_of("math.sum([1, a, \"s\", 5])"), 6);
  EXPECT_EQ(value_of("math.max([3, a, 5])"), 5);
  EXPECT_EQ(value_of("math.min([3, a, 5])"), 3);
  EXPECT_EQ(value_of("math.mean([1, 3])"), 2);
  EXPECT_EQ(value_of("math.max([])"), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::isnan(value_of("math.std_dev([1])")));
  EXPECT_FALSE(eval_text("math.median([1, a])"));
  EXPECT_FALSE(eval_text("math.mean([])"));
  EXPECT_FALSE(eval_text("math.sum(3)"));
}

TEST(Arith, RandomIsInItsRange) {
  for (int i = 0; i < 100; ++i) {
    const double r = value_of("math.random(5)");
    EXPECT_GE(r, 0);
    EXPECT_LT(r, 5);
    const double u = value_of("math.random");
    EXPECT_GE(u, 0);
    EXPECT_LT(u, 1);
  }
}

}  // namespace
}  // namespace teamd
