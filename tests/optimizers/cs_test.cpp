// Standard CS: Levy flights scaled by the distance to the best nest, two rounds per iteration.
#include "cs/cs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

using testing::cube;

TEST(Cs, TheBestNestDoesNotFlyAndTheOthersMoveInProportionToTheirDistance) {
  // step_j = alpha * levy * (nest_j - best_j) * N(0,1): zero for the best nest. With alpha =
  // 0.01 the typical relative move |candidate - nest| / |nest - best| is small: its median over
  // components is 0.01 * median|levy * N| < 0.01 (measured 0.0036 here), while the heavy tail
  // makes a few moves far larger than the median (largest of 96 measured 0.14, 40 medians).
  const CsFactory factory;
  const std::size_t nests = 25, dim = 4;
  auto cs = factory.create({cube(dim, -1e6, 1e6), nests, 5, 21, {}});
  const Batch initial = cs->ask();
  std::vector<double> costs(nests);
  for (std::size_t i = 0; i < nests; ++i) costs[i] = testing::sphere(initial.row(i));
  const std::size_t best =
      static_cast<std::size_t>(std::ranges::min_element(costs) - costs.begin());
  cs->tell(costs);
  const Batch& flown = cs->ask();
  std::vector<double> relative_moves;
  for (std::size_t i = 0; i < nests; ++i)
    for (std::size_t j = 0; j < dim; ++j) {
      const double move = flown.row(i)[j] - initial.row(i)[j];
      if (i == best) {
        EXPECT_EQ(move, 0.0);
        continue;
      }
      relative_moves.push_back(std::abs(move / (initial.row(i)[j] - initial.row(best)[j])));
    }
  std::ranges::sort(relative_moves);
  const double median = relative_moves[relative_moves.size() / 2];
  EXPECT_GT(median, 1e-4);
  EXPECT_LT(median, 0.01);
  EXPECT_GT(relative_moves.back(), 10.0 * median);
}

TEST(Cs, DefaultsAreYangAndDebs) {
  const CsFactory factory;
  EXPECT_EQ(factory.default_population(), 25u);
  EXPECT_EQ(factory.default_iterations(), 20u);
  const CsOptions defaults;
  EXPECT_DOUBLE_EQ(defaults.pa, 0.25);
  EXPECT_DOUBLE_EQ(defaults.alpha, 0.01);
  EXPECT_DOUBLE_EQ(defaults.beta, 1.5);
  EXPECT_EQ(factory.initial_evaluations(25), 25u);
  EXPECT_EQ(factory.evaluations_per_iteration(25), 50u);
}

}  // namespace
}  // namespace tuner::optimizers
