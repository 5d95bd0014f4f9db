// MCS's new nests (Eqs. 48-49), greedy replacement and the shared discovery step.
#include "mcs/mcs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

using testing::cube;

std::vector<std::vector<double>> rows(const Batch& batch) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < batch.size(); ++i)
    out.emplace_back(batch.row(i).begin(), batch.row(i).end());
  return out;
}

TEST(Mcs, NewNestsFollowEquation49AndReplaceGreedily) {
  // T = 2, st = 1: a candidate is w(t) nest + U(0,1) / 2 per component, with w(1) = 0.7894004
  // (sp = 0.5) and w(2) = 0.5839397 (sp = 1). pa = 0 makes the discovery round ask for the nests
  // themselves, so it shows which candidates the greedy step kept.
  const McsFactory factory;
  auto mcs = factory.create({cube(2, -10, 10), 4, 2, 11, {1.0, 0.0, 0.9, 0.4}});
  const auto initial = rows(mcs->ask());
  mcs->tell(std::vector<double>{1, 2, 3, 4});

  const auto first = rows(mcs->ask());
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      const double step = first[i][j] - 0.7894004 * initial[i][j];
      EXPECT_GE(step, -1e-6);
      EXPECT_LT(step, 0.5 + 1e-6);
    }
  mcs->tell(std::vector<double>{0, 5, 0, 5});  // nests 0 and 2 improve, 1 and 3 do not
  EXPECT_EQ(mcs->iteration(), 0u);             // the iteration is not over yet

  const auto kept = rows(mcs->ask());
  EXPECT_EQ(kept[0], first[0]);
  EXPECT_EQ(kept[1], initial[1]);
  EXPECT_EQ(kept[2], first[2]);
  EXPECT_EQ(kept[3], initial[3]);
  mcs->tell(std::vector<double>{0, 2, 0, 4});
  EXPECT_EQ(mcs->iteration(), 1u);

  const auto second = rows(mcs->ask());
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      const double step = second[i][j] - 0.5839397 * kept[i][j];
      EXPECT_GE(step, -1e-6);
      EXPECT_LT(step, 0.5 + 1e-6);
    }
}

TEST(Mcs, Equation49StepIsUniformOnZeroToStOverT) {
  // 50 nests x 10 components: the mean of (candidate - w nest) T / st is that of U(0, 1), 0.5,
  // standard error 0.013.
  const McsFactory factory;
  const std::size_t nests = 50, dim = 10, iterations = 4;
  auto mcs = factory.create({cube(dim, -100, 100), nests, iterations, 5, {2.0, 0.25, 0.9, 0.4}});
  const auto initial = rows(mcs->ask());
  mcs->tell(std::vector<double>(nests, 1.0));
  const auto candidates = rows(mcs->ask());
  const double w = 0.5 * std::exp(-1.0 / 16.0) + 0.4;  // sp = 1/4
  double sum = 0.0;
  for (std::size_t i = 0; i < nests; ++i)
    for (std::size_t j = 0; j < dim; ++j) {
      const double u = (candidates[i][j] - w * initial[i][j]) * iterations / 2.0;
      EXPECT_GE(u, -1e-9);
      EXPECT_LT(u, 1.0 + 1e-9);
      sum += u;
    }
  EXPECT_NEAR(sum / (nests * dim), 0.5, 0.065);
}

TEST(Mcs, DiscoveryMovesComponentsByAFractionOfTheDifferenceOfTwoNests) {
  // pa = 1: every component of nest i moves by f (nest_P - nest_Q) for one pair (P, Q) and one
  // f in [0, 1). Nests are the initial ones (the new-nest round is refused by high costs).
  const McsFactory factory;
  const std::size_t nests = 6, dim = 4;
  auto mcs = factory.create({cube(dim, -1000, 1000), nests, 3, 9, {0.01, 1.0, 0.9, 0.4}});
  const auto initial = rows(mcs->ask());
  mcs->tell(std::vector<double>(nests, 1.0));
  mcs->ask();
  mcs->tell(std::vector<double>(nests, 2.0));
  const auto discovered = rows(mcs->ask());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < nests; ++i) {
    bool explained = false;
    for (std::size_t p = 0; p < nests && !explained; ++p)
      for (std::size_t q = 0; q < nests && !explained; ++q) {
        if (p == q) continue;
        const double f = (discovered[i][0] - initial[i][0]) / (initial[p][0] - initial[q][0]);
        if (f < 0.0 || f >= 1.0) continue;
        bool all = true;
        for (std::size_t j = 1; j < dim; ++j)
          all = all && std::abs(discovered[i][j] - initial[i][j] -
                                f * (initial[p][j] - initial[q][j])) < 1e-9;
        explained = all;
      }
    if (discovered[i] == initial[i]) continue;  // P(i) == Q(i): no move
    bool clamped = false;
    for (double x : discovered[i]) clamped = clamped || std::abs(x) == 1000.0;
    if (clamped) continue;  // bound handling changed the move
    EXPECT_TRUE(explained) << "nest " << i;
    ++moved;
  }
  EXPECT_GE(moved, 3u);
}

TEST(Mcs, DefaultsAreThePapersTable3) {
  const McsFactory factory;
  EXPECT_EQ(factory.default_population(), 25u);
  EXPECT_EQ(factory.default_iterations(), 20u);
  const McsOptions defaults;
  EXPECT_DOUBLE_EQ(defaults.st, 0.01);
  EXPECT_DOUBLE_EQ(defaults.pa, 0.25);
  EXPECT_DOUBLE_EQ(defaults.w_max, 0.9);
  EXPECT_DOUBLE_EQ(defaults.w_min, 0.4);
  EXPECT_EQ(factory.evaluations_per_iteration(25), 50u);
}

}  // namespace
}  // namespace tuner::optimizers

namespace tuner::optimizers {
namespace {

double median_best(const testing::Objective& objective, std::size_t dim) {
  const McsFactory factory;
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 9; ++seed) {
    auto mcs = factory.create({cube(dim, -5.12, 5.12), 25, 20, seed, {}});
    best.push_back(testing::run_to_end(*mcs, objective).best_cost);
  }
  std::ranges::sort(best);
  return best[best.size() / 2];
}

TEST(Mcs, Equation49FavoursTheOrigin) {
  // Eq. 49 shrinks every nest toward 0, so the same bowl is found far better when its minimum
  // is at the origin than at (2, 2, 2) (paper budget, 25 nests x 20 iterations). Measured
  // medians: 4.1e-6 and 0.091; the test asks for a factor of 100 (measured about 22000).
  const double at_origin = median_best(testing::sphere, 3);
  const double shifted = median_best(
      [](std::span<const double> x) {
        double sum = 0.0;
        for (double xi : x) sum += (xi - 2.0) * (xi - 2.0);
        return sum;
      },
      3);
  EXPECT_LT(100.0 * at_origin, shifted);
}

}  // namespace
}  // namespace tuner::optimizers
