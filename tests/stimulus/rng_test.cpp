// The portable generator against the published reference vectors, and its distributions' moments.
#include "lgmd/stimulus/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lgmd::stimulus {
namespace {

TEST(Rng, SplitMix64MatchesReferenceVector) {
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, Xoshiro256StarStarMatchesReferenceVector) {
  // The first outputs of xoshiro256** from state {1, 2, 3, 4} (reference implementation).
  Rng rng(std::array<std::uint64_t, 4>{1, 2, 3, 4});
  EXPECT_EQ(rng.next(), 11520ULL);
  EXPECT_EQ(rng.next(), 0ULL);
  EXPECT_EQ(rng.next(), 1509978240ULL);
  EXPECT_EQ(rng.next(), 1215971899390074240ULL);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42);
  Rng b(42);
  Rng c(43);
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    const std::uint64_t va = a.next();
    EXPECT_EQ(va, b.next());
    differ += va != c.next() ? 1 : 0;
  }
  EXPECT_EQ(differ, 100);
}

TEST(Rng, UniformIsInUnitIntervalWithMeanOneHalf) {
  Rng rng(7);
  double sum = 0.0;
  constexpr int kN = 200000;
  for (int k = 0; k < kN; ++k) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / kN, 0.5, 0.005);
}

TEST(Rng, GaussianHasZeroMeanUnitVarianceAndNormalTails) {
  Rng rng(11);
  constexpr int kN = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  int beyond2 = 0;
  for (int k = 0; k < kN; ++k) {
    const double g = rng.gaussian();
    ASSERT_TRUE(std::isfinite(g));
    sum += g;
    sum2 += g * g;
    beyond2 += std::fabs(g) > 2.0 ? 1 : 0;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.01);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.02);
  EXPECT_NEAR(static_cast<double>(beyond2) / kN, 0.0455, 0.003);  // P(|Z| > 2) = 4.55 %
}

TEST(Rng, HashIsDeterministicAndSensitiveToEveryArgument) {
  EXPECT_EQ(hash64(1, 2, 3), hash64(1, 2, 3));
  EXPECT_NE(hash64(1, 2, 3), hash64(0, 2, 3));
  EXPECT_NE(hash64(1, 2, 3), hash64(1, 0, 3));
  EXPECT_NE(hash64(1, 2, 3), hash64(1, 2, 0));
  EXPECT_NE(hash64(1, 2, 3), hash64(1, 3, 2));
}

}  // namespace
}  // namespace lgmd::stimulus
