// CMA-ES: the tutorial's defaults, the initial mean, the bound handling and the IPOP restarts.
#include "cmaes/cmaes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

using testing::cube;

TEST(Cmaes, DefaultPopulationIsTheTutorials) {
  // 4 + floor(3 ln n).
  EXPECT_EQ(cmaes_default_population(1), 4u);
  EXPECT_EQ(cmaes_default_population(2), 6u);
  EXPECT_EQ(cmaes_default_population(5), 8u);
  EXPECT_EQ(cmaes_default_population(9), 10u);
  EXPECT_EQ(cmaes_default_population(20), 12u);
  // The factory's default is that of the 9 gains of ISMC and MISMC, and of 8 and 10.
  for (std::size_t n = 8; n <= 10; ++n)
    EXPECT_EQ(cmaes_default_population(n), CmaesFactory().default_population());
}

TEST(Cmaes, StartsAtTheFirstWarmStartRowOrElseAtTheBoxCentre) {
  const Box box{{-1.0, 10.0}, {3.0, 20.0}};
  const Cmaes centred({box, 6, 5, 1, {}}, {});
  EXPECT_EQ(centred.mean()[0], 0.5);
  EXPECT_EQ(centred.mean()[1], 0.5);
  OptimizerSetup setup{box, 6, 5, 1, {}};
  setup.initial = Batch(2, 2);
  setup.initial.row(0)[0] = 0.0;
  setup.initial.row(0)[1] = 19.0;
  setup.initial.row(1)[0] = 3.0;
  setup.initial.row(1)[1] = 10.0;
  const Cmaes warm(setup, {});
  EXPECT_DOUBLE_EQ(warm.mean()[0], 0.25);
  EXPECT_DOUBLE_EQ(warm.mean()[1], 0.9);
  EXPECT_EQ(warm.sigma(), CmaesOptions{}.sigma0);
}

TEST(Cmaes, AFarWarmStartRowMovesTheMeanByAClippedStepOnly) {
  // Rows 1..3 of the warm start sit in a corner, 10 sigma0 per coordinate from the mean (row 0,
  // the box centre), and are the best: unclipped they would pull the mean about 0.45 per
  // coordinate; clipped, each step's Mahalanobis length (C = I) is at most sqrt(n) + 2n/(n + 2),
  // so the mean moves by at most sigma0 times that.
  const std::size_t n = 4;
  OptimizerSetup setup{cube(n, 0, 1), 8, 5, 1, {}};
  setup.initial = Batch(4, n);
  for (std::size_t j = 0; j < n; ++j) setup.initial.row(0)[j] = 0.5;
  const CmaesOptions options{.sigma0 = 0.05};
  Cmaes cmaes(setup, options);
  const Batch& first = cmaes.ask();
  std::vector<double> costs(first.size(), 10.0);
  costs[1] = costs[2] = costs[3] = 0.0;
  costs[0] = 5.0;
  cmaes.tell(costs);
  const double clip = std::sqrt(double(n)) + 2.0 * double(n) / (double(n) + 2.0);
  const Eigen::VectorXd centre = Eigen::VectorXd::Constant(n, 0.5);
  EXPECT_LE((cmaes.mean() - centre).norm(), options.sigma0 * clip * (1 + 1e-12));
  EXPECT_GT((cmaes.mean() - centre).norm(), 0.5 * options.sigma0 * clip);
}

TEST(Cmaes, FindsAMinimumInACornerOfTheBox) {
  // sum (x_i - 3)^2 on [-1, 1]^3: the minimum of the box is the corner (1, 1, 1), cost 12.
  // The clamp reaches the bound, and the clipped steps let the mean converge there.
  auto cmaes = CmaesFactory().create({cube(3, -1, 1), 8, 100, 2, {}});
  const auto result = testing::run_to_end(*cmaes, [](std::span<const double> x) {
    double sum = 0.0;
    for (double xi : x) sum += (xi - 3.0) * (xi - 3.0);
    return sum;
  });
  EXPECT_LT(result.best_cost - 12.0, 1e-9);
}

TEST(Cmaes, AFlatCostRestartsWithADoubledPopulation) {
  // Equal costs meet tolfun after 10 + ceil(30 n / lambda) generations; IPOP then doubles
  // lambda: 6, 12, 24, 48, and the last generation is cut to the 6 x 201 evaluations' rest.
  Cmaes cmaes({cube(2, -1, 1), 6, 200, 3, {}}, {});
  std::vector<std::size_t> sizes;
  std::size_t evaluations = 0;
  while (!cmaes.finished()) {
    const Batch& b = cmaes.ask();
    if (sizes.empty() || sizes.back() != b.size()) sizes.push_back(b.size());
    evaluations += b.size();
    cmaes.tell(std::vector<double>(b.size(), 1.0));
  }
  EXPECT_EQ(sizes, (std::vector<std::size_t>{6, 12, 24, 48, 18}));
  EXPECT_EQ(evaluations, 6u * 201u);
  EXPECT_EQ(cmaes.restarts(), 4u);
  EXPECT_EQ(cmaes.last_stop(), CmaesStop::tolfun);
  EXPECT_LT(cmaes.total_iterations(), 200u);
  EXPECT_EQ(cmaes.iteration(), cmaes.total_iterations());

  Cmaes single({cube(2, -1, 1), 6, 200, 3, {}}, {.restarts = 0});
  while (!single.finished()) {
    const Batch& b = single.ask();
    EXPECT_EQ(b.size(), 6u);
    single.tell(std::vector<double>(b.size(), 1.0));
  }
  EXPECT_EQ(single.restarts(), 0u);
}

TEST(Cmaes, ALocalRestartStartsFromTheBestPointSoFar) {
  // Generation 0's candidate 2 costs 0, every later one 1: the flat costs meet tolfun and the
  // run restarts. With restart_mean = 1 the new run's mean is that best candidate (in box
  // coordinates of [-1, 1]^3) and its sigma sigma0 * restart_sigma; with the default, a uniform
  // mean, which misses it.
  auto restarted_mean = [](const CmaesOptions& options, std::vector<double>& best) {
    Cmaes cmaes({cube(3, -1, 1), 6, 400, 5, {}}, options);
    bool first = true;
    while (cmaes.restarts() == 0) {
      const Batch& b = cmaes.ask();
      if (cmaes.restarts() > 0) break;
      std::vector<double> costs(b.size(), 1.0);
      if (first) {
        costs[2] = 0.0;
        best.assign(b.row(2).begin(), b.row(2).end());
      }
      first = false;
      cmaes.tell(costs);
    }
    EXPECT_EQ(cmaes.last_stop(), CmaesStop::tolfun);
    return std::pair(Eigen::VectorXd(cmaes.mean()), cmaes.sigma());
  };
  std::vector<double> best;
  const CmaesOptions local{.sigma0 = 0.4, .restart_mean = 1, .restart_sigma = 0.25};
  const auto [mean, sigma] = restarted_mean(local, best);
  ASSERT_EQ(best.size(), 3u);
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(-1.0 + 2.0 * mean[j], best[j]);
  EXPECT_DOUBLE_EQ(sigma, 0.4 * 0.25);
  const auto [uniform, sigma_uniform] = restarted_mean({.sigma0 = 0.4}, best);
  EXPECT_GT((-1.0 + 2.0 * uniform.array() - Eigen::Map<const Eigen::ArrayXd>(best.data(), 3))
                .abs()
                .maxCoeff(),
            1e-3);
  EXPECT_EQ(sigma_uniform, 0.4);
}

TEST(Cmaes, AConvergedRunRestartsOnTolfunOrTolxAndSearchesAgain) {
  // The sphere converges within a few hundred generations; the restart then starts from a new
  // mean with sigma0 and a larger population.
  Cmaes cmaes({cube(3, -5, 5), 7, 600, 4, {}}, {});
  std::size_t generations_to_restart = 0;
  while (!cmaes.finished() && cmaes.restarts() == 0) {
    cmaes.tell([&] {
      const Batch& b = cmaes.ask();
      std::vector<double> costs(b.size());
      for (std::size_t i = 0; i < b.size(); ++i) costs[i] = testing::sphere(b.row(i));
      return costs;
    }());
    ++generations_to_restart;
    if (cmaes.last_stop() != CmaesStop::none) break;
  }
  ASSERT_NE(cmaes.last_stop(), CmaesStop::none);
  EXPECT_TRUE(cmaes.last_stop() == CmaesStop::tolfun || cmaes.last_stop() == CmaesStop::tolx)
      << to_string(cmaes.last_stop());
  EXPECT_LT(generations_to_restart, 600u);
  cmaes.ask();
  EXPECT_EQ(cmaes.restarts(), 1u);
  EXPECT_EQ(cmaes.population(), 14u);
  EXPECT_EQ(cmaes.sigma(), CmaesOptions{}.sigma0);
}

TEST(Cmaes, SigmaShrinksOnTheSphere) {
  // Step-size control: converging on the sphere, sigma falls by orders of magnitude; a broken
  // p_sigma or d_sigma keeps it near sigma0 or lets it grow.
  Cmaes cmaes({cube(4, -5, 5), 8, 60, 5, {}}, {});
  while (!cmaes.finished()) {
    const Batch& b = cmaes.ask();
    std::vector<double> costs(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) costs[i] = testing::shifted_sphere(b.row(i));
    cmaes.tell(costs);
  }
  EXPECT_EQ(cmaes.restarts(), 0u);
  EXPECT_LT(cmaes.sigma(), 1e-2 * CmaesOptions{}.sigma0);
  // And the mean sits at the minimum, (2, 1.3, 0.6, -0.1) in [-5, 5]^4.
  for (std::size_t j = 0; j < 4; ++j)
    EXPECT_NEAR(-5.0 + 10.0 * cmaes.mean()[static_cast<Eigen::Index>(j)],
                testing::shifted_sphere_centre(j), 1e-2);
}

TEST(Cmaes, ReachesASphereMinimumOnAFaceOfTheBox) {
  // sum x_i^2 + (x_0 - (-2))^2 on [-1, 1]^4: the box's minimum lies on the face x_0 = -1 (cost
  // 1). Clamped samples keep their clamped step, so the mean reaches the face and sigma shrinks
  // in the other coordinates.
  auto cmaes = CmaesFactory().create({cube(4, -1, 1), 8, 300, 3, {}});
  const auto result = testing::run_to_end(*cmaes, [](std::span<const double> x) {
    double sum = (x[0] + 2.0) * (x[0] + 2.0);
    for (std::size_t i = 1; i < x.size(); ++i) sum += x[i] * x[i];
    return sum;
  });
  EXPECT_LT(result.best_cost - 1.0, 1e-8);
}

TEST(Cmaes, ReachesRosenbrocksMinimum) {
  // 4-D Rosenbrock on [-2, 2]^4, minimum 0 at (1, 1, 1, 1): the curved valley needs C adapted.
  auto cmaes = CmaesFactory().create({cube(4, -2, 2), 8, 1500, 1, {}});
  const auto result = testing::run_to_end(*cmaes, testing::rosenbrock);
  EXPECT_LT(result.best_cost, 1e-8);
}

TEST(Cmaes, AStalledRunRestarts) {
  // A cost that improves by 1e-9 relative per generation never meets tolfun (the costs of a
  // generation differ by the sample's position) but stalls: the run restarts on `stall`.
  Cmaes cmaes({cube(2, -1, 1), 6, 400, 3, {}}, {});
  double level = 1.0;
  while (!cmaes.finished() && cmaes.restarts() == 0) {
    const Batch& b = cmaes.ask();
    if (cmaes.restarts() > 0) break;
    std::vector<double> costs(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) costs[i] = level * (1.0 + 1e-3 * b.row(i)[0]);
    level *= 1.0 - 1e-9;
    cmaes.tell(costs);
  }
  EXPECT_EQ(cmaes.restarts(), 1u);
  EXPECT_EQ(cmaes.last_stop(), CmaesStop::stall);
  // With tolstall = 0 the same run never stalls.
  Cmaes never({cube(2, -1, 1), 6, 60, 3, {}}, {.tolstall = 0.0});
  level = 1.0;
  while (!never.finished()) {
    const Batch& b = never.ask();
    std::vector<double> costs(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) costs[i] = level * (1.0 + 1e-3 * b.row(i)[0]);
    level *= 1.0 - 1e-9;
    never.tell(costs);
  }
  EXPECT_NE(never.last_stop(), CmaesStop::stall);
}

TEST(Cmaes, BipopAlternatesItsRegimesByTheEvaluationsEachHasSpent) {
  // Equal costs end every run on tolfun. Hansen 2009: the first run is large; each restart
  // starts a small run while the small regime has spent less than the large one, else the next
  // large run with a doubled population and sigma0. A small run's lambda lies between
  // lambda0 (ratio 1 here: floor(lambda0 (lambda_l / (2 lambda0))^(U^2)) with lambda_l >= 2
  // lambda0) and half the last large one, and its sigma between sigma0 / 100 and sigma0.
  const std::size_t lambda0 = 6;
  Cmaes cmaes({cube(2, -1, 1), lambda0, 3000, 3, {}}, {.restarts = 2});
  std::size_t large = 0, small = 0, seen_restarts = 0, last_large = lambda0;
  std::size_t large_runs = 0, small_runs = 0;
  double small_sigma_min = CmaesOptions{}.sigma0;
  bool current_large = true;
  while (!cmaes.finished()) {
    const Batch& b = cmaes.ask();
    if (cmaes.restarts() != seen_restarts) {
      seen_restarts = cmaes.restarts();
      // The regime this restart must pick, from the evaluations counted here.
      const bool expect_large = !(small < large);
      EXPECT_EQ(cmaes.regime() == CmaesRegime::large, expect_large) << "restart " << seen_restarts;
      current_large = expect_large;
      if (expect_large) {
        ++large_runs;
        last_large *= 2;
        EXPECT_EQ(cmaes.population(), last_large);
        EXPECT_EQ(cmaes.sigma(), CmaesOptions{}.sigma0);
      } else {
        ++small_runs;
        EXPECT_GE(cmaes.population(), 2u);
        EXPECT_LE(cmaes.population(), std::max(lambda0, last_large / 2));
        EXPECT_LE(cmaes.sigma(), CmaesOptions{}.sigma0);
        EXPECT_GE(cmaes.sigma(), CmaesOptions{}.sigma0 / 100.0);
        // One U draws both: recovered from sigma, it gives the run's lambda.
        const double u = -std::log10(cmaes.sigma() / CmaesOptions{}.sigma0) / 2.0;
        const double ratio = 0.5 * double(last_large) / double(lambda0);
        EXPECT_EQ(
            cmaes.population(),
            std::max<std::size_t>(
                2, static_cast<std::size_t>(std::floor(double(lambda0) * std::pow(ratio, u * u)))));
        small_sigma_min = std::min(small_sigma_min, cmaes.sigma());
      }
    }
    (current_large ? large : small) += b.size();
    cmaes.tell(std::vector<double>(b.size(), 1.0));
    EXPECT_EQ(cmaes.regime_evaluations(CmaesRegime::large), large);
    EXPECT_EQ(cmaes.regime_evaluations(CmaesRegime::small), small);
  }
  EXPECT_GE(large_runs, 2u);
  EXPECT_GE(small_runs, 2u);
  EXPECT_LT(small_sigma_min, 0.5 * CmaesOptions{}.sigma0);
}

TEST(Cmaes, StartOneSamplesGenerationZeroUniformlyAndStartsFromItsBest) {
  // sigma0 = 0.01 keeps start = 0's generation 0 within a few hundredths of the box's width of
  // the centre; start = 1 spreads it over the box, and the run starts from its best point.
  const std::size_t n = 3, lambda = 30;
  const CmaesOptions around{.sigma0 = 0.01}, uniform{.sigma0 = 0.01, .start = 1};
  Cmaes centred({cube(n, -10, 10), lambda, 5, 4, {}}, around);
  Cmaes spread({cube(n, -10, 10), lambda, 5, 4, {}}, uniform);
  auto widest = [&](const Batch& b) {
    double w = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i)
      for (double v : b.row(i)) w = std::max(w, std::abs(v));
    return w;
  };
  EXPECT_LT(widest(centred.ask()), 1.0);
  const Batch first = spread.ask();
  EXPECT_GT(widest(first), 8.0);
  std::vector<double> costs(lambda);
  for (std::size_t i = 0; i < lambda; ++i) costs[i] = testing::shifted_sphere(first.row(i));
  const auto best = std::ranges::min_element(costs) - costs.begin();
  spread.tell(costs);
  for (std::size_t j = 0; j < n; ++j)
    EXPECT_DOUBLE_EQ(spread.mean()[static_cast<Eigen::Index>(j)],
                     (first.row(static_cast<std::size_t>(best))[j] + 10.0) / 20.0);
  EXPECT_EQ(spread.sigma(), 0.01);  // generation 0 did not adapt sigma
  // Generation 1 samples around that point.
  EXPECT_LT(widest(spread.ask()), widest(first));
}

// A bowl around the box centre with its floor at 1, and a well of depth 0 around (3.5, ..., 3.5)
// whose basin (where it is below the bowl) holds some 10 % of [-5, 5]^3: most uniform samples
// of 30 points have one there.
double centre_trap(std::span<const double> x) {
  double near_centre = 0.0, near_well = 0.0;
  for (double xi : x) {
    near_centre += xi * xi;
    near_well += (xi - 3.5) * (xi - 3.5);
  }
  return std::min(1.0 + 0.05 * near_centre, 0.06 * near_well);
}

TEST(Cmaes, StartOneFindsAWellTheCentredStartConvergesPast) {
  // One run each (no restarts), seeds 1..10: from the centre, sigma0 = 0.03 settles in the bowl
  // (cost 1); from the best of a uniform generation 0, the run starts in the well's basin when
  // a sample fell there, and converges to its floor.
  std::size_t centred_found = 0, uniform_found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    for (double start : {0.0, 1.0}) {
      Cmaes cmaes({cube(3, -5, 5), 30, 60, seed, {}},
                  {.sigma0 = 0.03, .restarts = 0, .start = start});
      const bool found = testing::run_to_end(cmaes, centre_trap).best_cost < 1e-6;
      (start == 0.0 ? centred_found : uniform_found) += found;
    }
  EXPECT_LE(centred_found, 1u);
  EXPECT_GE(uniform_found, 8u);
}

// Evaluations until a run's best cost falls below `target` on a rotated ellipsoid of condition
// 1e6 in n = 8 (minimum 0 at 0.3 in each coordinate of [-1, 1]^8), or the budget if never.
std::size_t evaluations_to(double target, const CmaesOptions& options, std::uint64_t seed) {
  const std::size_t n = 8;
  auto ellipsoid = [n](std::span<const double> x) {
    // y = H (x - 0.3) with H the orthogonal Householder reflection I - 2 v v^T / n (v = ones):
    // the axes are not the box's, so C must learn a rotated shape.
    double shift_sum = 0.0;
    for (double xi : x) shift_sum += xi - 0.3;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double y = (x[i] - 0.3) - 2.0 * shift_sum / static_cast<double>(n);
      sum += std::pow(1e6, static_cast<double>(i) / static_cast<double>(n - 1)) * y * y;
    }
    return sum;
  };
  Cmaes cmaes({cube(n, -1, 1), 10, 3000, seed, {}}, options);
  std::size_t evaluations = 0;
  while (!cmaes.finished()) {
    const Batch& b = cmaes.ask();
    std::vector<double> costs(b.size());
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < b.size(); ++i)
      best = std::min(best, costs[i] = ellipsoid(b.row(i)));
    evaluations += b.size();
    if (best < target) return evaluations;
    cmaes.tell(costs);
  }
  return evaluations;
}

TEST(Cmaes, ActiveUpdateLearnsAnIllConditionedShapeFaster) {
  // The negative weights shrink C along the worst samples' directions: on the rotated ellipsoid
  // the active run reaches 1e-10 in clearly fewer evaluations than the positive update alone, in
  // every seed. A wrong sign or scale of the negative weights slows it or breaks C (a numerical
  // restart, which would show as no progress).
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const std::size_t passive = evaluations_to(1e-10, {.restarts = 0}, seed);
    const std::size_t active = evaluations_to(1e-10, {.restarts = 0, .active = 1}, seed);
    std::printf("seed %llu: passive %zu, active %zu\n", static_cast<unsigned long long>(seed),
                passive, active);
    EXPECT_LT(passive, 30010u);  // the positive update converges too
    EXPECT_LT(static_cast<double>(active), 0.8 * static_cast<double>(passive));
  }
}

TEST(Cmaes, StartOneIsDeterministicBySeed) {
  const CmaesOptions o{.tolstall = 0, .start = 1};
  Cmaes a({cube(4, -2, 2), 12, 40, 8, {}}, o), b({cube(4, -2, 2), 12, 40, 8, {}}, o);
  EXPECT_EQ(testing::run_to_end(a, testing::rosenbrock).best_cost,
            testing::run_to_end(b, testing::rosenbrock).best_cost);
  EXPECT_EQ(a.mean(), b.mean());
}

}  // namespace
}  // namespace tuner::optimizers
