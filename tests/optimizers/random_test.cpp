// The RNG's own distributions: ranges and moments with a fixed seed.
#include "tuner/swarm/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tuner::swarm {
namespace {

constexpr int kSamples = 200000;

TEST(Rng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(42), b(42), c(43);
  int equal_to_other_seed = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    if (x == c.next_u64()) ++equal_to_other_seed;
  }
  EXPECT_EQ(equal_to_other_seed, 0);
}

TEST(Rng, Uniform01IsInUnitIntervalWithMomentsOfUniform) {
  Rng rng(1);
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / kSamples;
  // Standard error of the mean: sqrt(1/12 / n) = 6.5e-4; 5 of them.
  EXPECT_NEAR(mean, 0.5, 3.3e-3);
  EXPECT_NEAR(sum_sq / kSamples - mean * mean, 1.0 / 12.0, 1e-3);
}

TEST(Rng, NormalHasZeroMeanUnitVarianceAndGaussianKurtosis) {
  Rng rng(2);
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int beyond_two_sigma = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double z = rng.normal();
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
    if (std::abs(z) > 2.0) ++beyond_two_sigma;
  }
  EXPECT_NEAR(sum / kSamples, 0.0, 0.012);     // 5 standard errors (1/sqrt(n) = 2.2e-3)
  EXPECT_NEAR(sum_sq / kSamples, 1.0, 0.016);  // sqrt(2/n) = 3.2e-3
  EXPECT_NEAR(sum_4 / kSamples, 3.0, 0.12);    // sqrt(96/n) = 0.022
  // P(|Z| > 2) = 0.0455 for a Gaussian.
  EXPECT_NEAR(static_cast<double>(beyond_two_sigma) / kSamples, 0.0455, 0.0025);
}

TEST(Rng, BelowIsUniformOverItsRange) {
  Rng rng(3);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const std::size_t k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  // Expected 10000 each, standard deviation 93.
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, PermutationHoldsEveryIndexOnce) {
  Rng rng(4);
  const std::vector<std::size_t> order = rng.permutation(25);
  std::vector<std::size_t> sorted = order;
  std::ranges::sort(sorted);
  for (std::size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], i);
  std::size_t fixed_points = 0;
  for (std::size_t i = 0; i < order.size(); ++i) fixed_points += order[i] == i;
  EXPECT_LT(fixed_points, 25u);  // not the identity
}

}  // namespace
}  // namespace tuner::swarm
