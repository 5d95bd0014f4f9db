// Standard PSO: the inertia weight falls linearly, the constriction variant uses Clerc-Kennedy's
// constants, and the velocity limit holds.
#include "pso/pso.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

using testing::cube;

TEST(Pso, InertiaFallsLinearlyFromWMaxAtTheFirstMoveToWMinAtTheLast) {
  const PsoFactory factory;
  const auto created = factory.create({cube(2, -1, 1), 5, 11, 1, {}});
  const auto& pso = dynamic_cast<const Pso&>(*created);
  EXPECT_DOUBLE_EQ(pso.velocity_rule(1).inertia, 0.9);
  EXPECT_DOUBLE_EQ(pso.velocity_rule(6).inertia, 0.65);
  EXPECT_DOUBLE_EQ(pso.velocity_rule(11).inertia, 0.4);
  EXPECT_DOUBLE_EQ(pso.velocity_rule(6).cognitive, 2.0);
  EXPECT_DOUBLE_EQ(pso.velocity_rule(6).social, 2.0);
  EXPECT_FALSE(pso.velocity_rule(6).attraction.has_value());  // r1, r2 random
}

TEST(Pso, ConstrictionVariantUsesClercKennedyConstants) {
  // chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)| with phi = 4.1: 0.7298, and chi * 2.05 = 1.49618.
  const double phi = 4.1;
  const double chi = 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
  const PsoFactory factory;
  const auto created = factory.create({cube(2, -1, 1), 5, 10, 1, {1, 0.9, 0.4, 2, 2, 0.2, 0.1}});
  const auto rule = dynamic_cast<const Pso&>(*created).velocity_rule(3);
  EXPECT_NEAR(rule.inertia, chi, 1e-4);
  EXPECT_NEAR(rule.cognitive, chi * 2.05, 1e-4);
  EXPECT_NEAR(rule.social, chi * 2.05, 1e-4);
}

TEST(Pso, VelocityNeverExceedsItsLimit) {
  // v_max = 0.05 of widths 2 and 20: |v| <= 0.1 and 1, even with costs that pull hard.
  const PsoFactory factory;
  auto created =
      factory.create({{{-1.0, -10.0}, {1.0, 10.0}}, 10, 30, 4, {0, 0.9, 0.4, 4, 4, 0.05, 0.05}});
  auto& pso = dynamic_cast<Pso&>(*created);
  std::size_t at_limit = 0;
  while (!pso.finished()) {
    const Batch& batch = pso.ask();
    std::vector<double> costs(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      costs[i] = testing::sphere(batch.row(i));
      const auto v = pso.velocity(i);
      EXPECT_LE(std::abs(v[0]), 0.1 + 1e-15);
      EXPECT_LE(std::abs(v[1]), 1.0 + 1e-15);
      at_limit += std::abs(v[1]) == 1.0;
    }
    pso.tell(costs);
  }
  EXPECT_GT(at_limit, 0u);  // the limit was reached, so it was tested
}

}  // namespace
}  // namespace tuner::optimizers
