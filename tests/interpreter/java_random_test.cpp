// JavaRandom gives java.util.Random's numbers for a seed (the values Java prints for
// new Random(S)), so that .set_random_seed(S) makes Jason's sequence.
#include "util/java_random.h"

#include <gtest/gtest.h>

namespace teamd {
namespace {

TEST(JavaRandom, NextIsJavasNextInt) {
  JavaRandom r(42);
  EXPECT_EQ(r.next(32), -1170105035);  // new Random(42).nextInt()
}

TEST(JavaRandom, NextDoubleForSeed20IsJasonsSequence) {
  // Jason's suite: .set_random_seed(20); math.random(10) ~ 7.320, then .random 0.206, 0.793.
  JavaRandom r(20);
  EXPECT_DOUBLE_EQ(r.next_double() * 10, 7.320427537419555);
  EXPECT_DOUBLE_EQ(r.next_double(), 0.20600366582289698);
  EXPECT_DOUBLE_EQ(r.next_double(), 0.7938483742301582);
  EXPECT_DOUBLE_EQ(r.next_double(), 0.1630765589278791);
}

TEST(JavaRandom, NextIntBoundedAsJava) {
  JavaRandom ten(42);
  for (int want : {0, 3, 8, 4, 0}) EXPECT_EQ(ten.next_int(10), want);
  JavaRandom sixteen(42);  // a power of two takes the high bits
  for (int want : {11, 0, 10, 0, 4}) EXPECT_EQ(sixteen.next_int(16), want);
  JavaRandom seven(-7);  // a negative seed
  for (int want : {4, 0, 4, 3, 0, 3, 3, 4, 0, 6, 3, 0}) EXPECT_EQ(seven.next_int(7), want);
}

TEST(JavaRandom, SetSeedRestartsTheSequence) {
  JavaRandom r(1);
  const double first = r.next_double();
  r.next_double();
  r.set_seed(1);
  EXPECT_EQ(r.next_double(), first);
}

}  // namespace
}  // namespace teamd
