// MPSO's update (Eqs. 40-41 with v^{t+1}) on a case computed by hand, and what its deterministic
// coefficients do to a swarm that starts at rest.
#include "mpso/mpso.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

using testing::cube;

TEST(Mpso, TwoParticlesInOneDimensionMoveAsComputedByHand) {
  // T = 2, so t = 1 has sp = 0.5 (w = 0.7894004, c r = 1.2211992 * 0.7788008 = 0.9510709) and
  // t = 2 has sp = 1 (w = 0.5839397, c r = 1.6321206 * 0.3678794 = 0.6004236). Particle a is
  // best throughout; b starts at rest at distance d = x_a - x_b from a.
  //   t = 1: v_b = c r (p_b - x_b) + c r (g - x_b) = 0.9510709 d, so x_b - x_b0 = 0.9510709 d.
  //   t = 2 (b got worse, p_b stays x_b0): v_b = w 0.9510709 d + c r (0 - 0.9510709 d)
  //          + c r (d - 0.9510709 d) = 0.0137008 d, so x_b - x_b0 = 0.9647718 d.
  const MpsoFactory factory;
  auto mpso = factory.create({cube(1, -10, 10), 2, 2, 7, {0.9, 0.4, 0.0}});
  const Batch& initial = mpso->ask();
  const double xa0 = initial.row(0)[0], xb0 = initial.row(1)[0];
  const double d = xa0 - xb0;
  ASSERT_GT(std::abs(d), 0.1);
  mpso->tell(std::vector<double>{1.0, 2.0});

  const Batch& first = mpso->ask();
  EXPECT_DOUBLE_EQ(first.row(0)[0], xa0);  // the best particle at rest stays put
  EXPECT_NEAR((first.row(1)[0] - xb0) / d, 0.9510709, 1e-7);
  mpso->tell(std::vector<double>{1.0, 3.0});
  EXPECT_EQ(mpso->iteration(), 1u);

  const Batch& second = mpso->ask();
  EXPECT_DOUBLE_EQ(second.row(0)[0], xa0);
  EXPECT_NEAR((second.row(1)[0] - xb0) / d, 0.9647718, 1e-7);
  mpso->tell(std::vector<double>{1.0, 3.0});
  EXPECT_TRUE(mpso->finished());
}

TEST(Mpso, FromRestTheFirstStepSendsEveryParticleOntoTheGlobalBest) {
  // At t = 1 of T = 20, c r = 0.9999938 and p = x, so x <- x + 0.9999938 (g - x): the whole
  // swarm lands within 6.2e-6 of its distance from g (docs/optimizers.md, "MPSO").
  const MpsoFactory factory;
  auto mpso = factory.create({cube(5, -5.12, 5.12), 30, 20, 3, {0.9, 0.4, 0.0}});
  const Batch initial = mpso->ask();
  std::vector<double> costs(initial.size());
  for (std::size_t i = 0; i < initial.size(); ++i) costs[i] = testing::sphere(initial.row(i));
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(costs.begin(), costs.end()) - costs.begin());
  mpso->tell(costs);
  const Batch& moved = mpso->ask();
  for (std::size_t i = 0; i < moved.size(); ++i)
    for (std::size_t j = 0; j < 5; ++j) {
      const double before = initial.row(i)[j] - initial.row(best)[j];
      const double after = moved.row(i)[j] - initial.row(best)[j];
      EXPECT_NEAR(after, 6.2344e-6 * before, 1e-9 + 1e-3 * std::abs(6.2344e-6 * before));
    }
}

TEST(Mpso, DefaultsAreThePapersTable2) {
  const MpsoFactory factory;
  EXPECT_EQ(factory.default_population(), 30u);
  EXPECT_EQ(factory.default_iterations(), 20u);
  const ParameterList params = factory.parameters();
  ASSERT_EQ(params.size(), 3u);
  EXPECT_EQ(params[0].name, "w_max");
  EXPECT_DOUBLE_EQ(params[0].default_value, 0.9);
  EXPECT_EQ(params[1].name, "w_min");
  EXPECT_DOUBLE_EQ(params[1].default_value, 0.4);
}

}  // namespace
}  // namespace tuner::optimizers
