// Uniform random search: uniform in the box, independent of the costs.
#include "random/random_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

// Every candidate after the first batch, for 400 batches of 25 (10,000 points).
std::vector<std::vector<double>> draws(const Box& box, double cost_scale) {
  auto optimizer = RandomSearchFactory().create({box, 25, 400, 5, {}});
  std::vector<std::vector<double>> out;
  std::vector<double> costs(25);
  bool first = true;
  while (!optimizer->finished()) {
    const Batch& batch = optimizer->ask();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (!first) out.emplace_back(batch.row(i).begin(), batch.row(i).end());
      costs[i] = cost_scale * testing::sphere(batch.row(i));
    }
    first = false;
    optimizer->tell(costs);
  }
  return out;
}

// Pearson's statistic of `counts` against equal expected counts.
double chi_square(const std::vector<double>& counts, double total) {
  const double expected = total / static_cast<double>(counts.size());
  double sum = 0.0;
  for (double c : counts) sum += (c - expected) * (c - expected) / expected;
  return sum;
}

const Box kBox{{-3.0, 0.0, 10.0}, {5.0, 1e-3, 20.0}};

TEST(RandomSearch, EachComponentIsUniformInItsInterval) {
  // 10 equal bins per dimension: the statistic has 9 degrees of freedom, and 27.88 is its 99.9 %
  // quantile. The seed is fixed, so the test is deterministic; a sampler off by a few per cent
  // of the width (a shifted or shrunk interval) gives statistics in the hundreds.
  const auto points = draws(kBox, 1.0);
  ASSERT_EQ(points.size(), 10000u);
  for (std::size_t j = 0; j < kBox.dim(); ++j) {
    std::vector<double> counts(10, 0.0);
    double sum = 0.0;
    for (const auto& p : points) {
      const double u = (p[j] - kBox.lower[j]) / (kBox.upper[j] - kBox.lower[j]);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      counts[static_cast<std::size_t>(u * 10.0)] += 1.0;
      sum += u;
    }
    EXPECT_LT(chi_square(counts, 10000.0), 27.88) << "dimension " << j;
    // The mean of 10,000 U(0, 1) has standard deviation 0.0029: within 4 of them.
    EXPECT_NEAR(sum / 10000.0, 0.5, 4 * 0.0029) << "dimension " << j;
  }
}

TEST(RandomSearch, ComponentsAreIndependent) {
  // 5 x 5 bins of two dimensions: 24 degrees of freedom, 99.9 % quantile 51.18.
  const auto points = draws(kBox, 1.0);
  for (std::size_t a = 0; a < kBox.dim(); ++a)
    for (std::size_t b = a + 1; b < kBox.dim(); ++b) {
      std::vector<double> counts(25, 0.0);
      for (const auto& p : points) {
        const auto bin = [&](std::size_t j) {
          return static_cast<std::size_t>(5.0 * (p[j] - kBox.lower[j]) /
                                          (kBox.upper[j] - kBox.lower[j]));
        };
        counts[5 * bin(a) + bin(b)] += 1.0;
      }
      EXPECT_LT(chi_square(counts, 10000.0), 51.18) << a << " x " << b;
    }
}

TEST(RandomSearch, TheCostsToldSteerNothing) { EXPECT_EQ(draws(kBox, 1.0), draws(kBox, -1.0)); }

}  // namespace
}  // namespace tuner::optimizers
