// random::Random: the numbers must not depend on the standard library, so the first
// outputs are checked against an independent implementation of splitmix64 + xoshiro256**
// (a few lines of Python, run once), and the normal deviates against their moments.
#include <gtest/gtest.h>

#include <cmath>

#include "random/random.h"

using pronk::random::Random;

TEST(Random, MatchesReferenceXoshiro256StarStar) {
  Random r(42);
  EXPECT_EQ(r.next_u64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(r.next_u64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(r.next_u64(), 0xae17533239e499a1ULL);
}

TEST(Random, SameSeedSameSequenceAndStateRestores) {
  Random a(7), b(7), c(8);
  for (int i = 0; i < 5; ++i) a.normal();
  b.set_state(a.state());
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs = differs || x != c.normal();
  }
  EXPECT_TRUE(differs);
}

TEST(Random, UniformAndNormalMoments) {
  Random r(1);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, sn4 = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
    sn4 += z * z * z * z;
  }
  EXPECT_GE(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  EXPECT_NEAR(su / n, 0.5, 0.005);
  // Standard errors: mean 1/sqrt(n) = 0.0022, variance sqrt(2/n) = 0.0032, kurtosis ~0.02.
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.015);
  EXPECT_NEAR(sn4 / n, 3.0, 0.1);
}
