// Each optimizer finds the minimum of sphere (5-D), Rosenbrock (2-D) and Rastrigin (2-D) within
// a stated budget, over seeds 1..10. Both the median and the worst seed are checked: the median
// says the optimizer works, the worst that no seed is far off (a run stuck in Rastrigin's nearest
// local minima, at 0.995, is allowed for the worst seed but not for the median).
//
// Thresholds: the values measured with these seeds (in the comments: median / worst, x86-64 GCC
// 12 Release) times about 100 for the median and 10 for the worst, rounded up to a power of ten,
// so that a change of compiler or libm (which moves the last bits of exp and pow, and so the
// whole trajectory) does not fail the test, while a broken update (which leaves costs near the
// initial swarm's best, 1e-2..1e0) does. Where a worst seed sits in one of Rastrigin's nearest
// local minima (0.995) the worst bound is 1.5, one ring of local minima; where the worst bound
// comes out below the median one, the median bound is lowered to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "benchmark_functions.hpp"
#include "optimizer_cases.hpp"

namespace tuner::optimizers::testing {
namespace {

struct Problem {
  std::string name;
  Objective objective;
  std::size_t dim;
  double low, high;
};

const Problem kSphere{"sphere", sphere, 5, -5.12, 5.12};
const Problem kRosenbrock{"rosenbrock", rosenbrock, 2, -2.048, 2.048};
const Problem kRastrigin{"rastrigin", rastrigin, 2, -5.12, 5.12};
const Problem kShiftedSphere{"shifted sphere", shifted_sphere, 5, -5.12, 5.12};
const Problem kRosenbrock4{"rosenbrock 4-D", rosenbrock, 4, -2.048, 2.048};

struct Expectation {
  const OptimizerFactory& factory;
  const Problem& problem;
  std::size_t iterations;
  double median_below;
  double worst_below;
  std::size_t population = 0;        // 0: the factory's default
  std::vector<double> options = {};  // empty: the defaults
};

void expect_converges(const Expectation& e) {
  std::vector<double> best;
  std::size_t evaluations = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto optimizer = e.factory.create({cube(e.problem.dim, e.problem.low, e.problem.high),
                                       e.population ? e.population : e.factory.default_population(),
                                       e.iterations, seed, e.options});
    const RunResult result = run_to_end(*optimizer, e.problem.objective);
    best.push_back(result.best_cost);
    evaluations = result.evaluations;
  }
  std::ranges::sort(best);
  const double median = best[best.size() / 2];
  std::printf("  %s: %zu evaluations, median %.3g, worst %.3g\n", e.problem.name.c_str(),
              evaluations, median, best.back());
  EXPECT_LT(median, e.median_below) << e.problem.name;
  EXPECT_LT(best.back(), e.worst_below) << e.problem.name;
}

TEST(Convergence, Mpso) {
  const MpsoFactory f;  // 30 particles x 100 iterations: 3030 evaluations
  expect_converges({f, kSphere, 100, 1e-8, 1e-5});       // 1.0e-10 / 3.0e-7
  expect_converges({f, kRosenbrock, 100, 1e-10, 1e-2});  // 2.6e-13 / 5.6e-4
  expect_converges({f, kRastrigin, 100, 1e-8, 1.5});     // 2.2e-11 / 0.995 (one seed)
}

TEST(Convergence, Pso) {
  const PsoFactory f;  // 30 particles x 100 iterations: 3030 evaluations
  expect_converges({f, kSphere, 100, 1e-4, 1e-4});      // 7.2e-7 / 1.5e-6
  expect_converges({f, kRosenbrock, 100, 1e-3, 1e-2});  // 6.1e-6 / 1.7e-4
  expect_converges({f, kRastrigin, 100, 1e-7, 1e-6});   // 9.5e-10 / 1.6e-8
}

TEST(Convergence, Mcs) {
  // 25 nests x 300 iterations x 2 rounds: 15025 evaluations. The optima of sphere and Rastrigin
  // are at the origin, where Eq. 49 pulls every nest; Rosenbrock's (1, 1) is found by the
  // discovery step alone, slowly (docs/optimizers.md).
  const McsFactory f;
  expect_converges({f, kSphere, 300, 1e-11, 1e-11});   // 2.6e-14 / 1.4e-13
  expect_converges({f, kRosenbrock, 300, 1e-1, 1.0});  // 3.2e-3 / 7.2e-2 (30x, 14x)
  expect_converges({f, kRastrigin, 300, 1e-8, 1e-8});  // 3.6e-10 / 9.4e-10
}

TEST(Convergence, Cs) {
  const CsFactory f;  // 25 nests x 300 iterations x 2 rounds: 15025 evaluations
  expect_converges({f, kSphere, 300, 1e-5, 1e-5});      // 4.1e-7 / 6.9e-7
  expect_converges({f, kRosenbrock, 300, 1e-1, 1e-1});  // 1.3e-3 / 9.1e-3 (77x, 11x)
  expect_converges({f, kRastrigin, 300, 1e-3, 1e-3});   // 1.4e-5 / 8.5e-5
}

}  // namespace
}  // namespace tuner::optimizers::testing

namespace tuner::optimizers::testing {
namespace {

// cmaes, de and jDE: the minimum is "found" below 1e-8 on every seed (measured median / worst
// in the comments, far below it), except the worst Rastrigin seed of cmaes (one ring, 1.5).
TEST(Convergence, Cmaes) {
  // The tutorial's lambda for the dimension: 8 for 4-D and 5-D, 6 for 2-D. IPOP restarts are on
  // (the default): a run that converges restarts, within the same evaluations.
  const CmaesFactory f;
  const std::size_t l5 = cmaes_default_population(5), l4 = cmaes_default_population(4),
                    l2 = cmaes_default_population(2);
  expect_converges({f, kSphere, 250, 1e-8, 1e-8, l5});         // 2008 ev.: 7.6e-16 / 1.9e-15
  expect_converges({f, kShiftedSphere, 250, 1e-8, 1e-8, l5});  // 2008 ev.: 1.0e-15 / 3.1e-15
  expect_converges({f, kRosenbrock, 250, 1e-8, 1e-8, l2});     // 1506 ev.: 1.9e-17 / 6.1e-16
  expect_converges({f, kRosenbrock4, 500, 1e-8, 1e-8, l4});    // 4008 ev.: 5.6e-16 / 1.2e-15
  expect_converges({f, kRastrigin, 1000, 1e-8, 1.5, l2});      // 6006 ev.: 0 / 0.38
}

TEST(Convergence, De) {
  // DE/rand/1/bin, 30 members. At F = 0.5 the population collapses in Rosenbrock's 4-D valley
  // before reaching (1, 1, 1, 1) (median 0.28 after 18030 evaluations, and the same after 60030:
  // premature convergence, docs/optimizers.md); F = 0.7 keeps enough spread.
  const DeFactory f;
  const std::vector<double> f07 = DeOptions::table().values({.F = 0.7});
  expect_converges({f, kSphere, 200, 1e-8, 1e-8});                // 6030 ev.: 7.3e-18 / 5.0e-17
  expect_converges({f, kShiftedSphere, 200, 1e-8, 1e-8});         // 6030 ev.: 9.1e-18 / 4.6e-17
  expect_converges({f, kRosenbrock, 200, 1e-8, 1e-8});            // 6030 ev.: 0 / 0
  expect_converges({f, kRosenbrock4, 1000, 1e-8, 1e-8, 0, f07});  // 30030 ev.: 0 / 0
  expect_converges({f, kRastrigin, 200, 1e-8, 1e-8});             // 6030 ev.: 0 / 0
}

TEST(Convergence, Jde) {
  const DeFactory f;  // 30 members
  const std::vector<double> jde = DeOptions::table().values({.variant = 1});
  expect_converges({f, kSphere, 200, 1e-8, 1e-8, 0, jde});         // 6030 ev.: 6.7e-18 / 2.2e-16
  expect_converges({f, kShiftedSphere, 200, 1e-8, 1e-8, 0, jde});  // 6030 ev.: 2.0e-17 / 8.6e-17
  expect_converges({f, kRosenbrock, 200, 1e-8, 1e-8, 0, jde});     // 6030 ev.: 1.2e-32 / 1.1e-27
  expect_converges({f, kRosenbrock4, 600, 1e-8, 1e-8, 0, jde});    // 18030 ev.: 5.9e-27 / 3.2e-19
  expect_converges({f, kRastrigin, 200, 1e-8, 1e-8, 0, jde});      // 6030 ev.: 0 / 0
}

}  // namespace
}  // namespace tuner::optimizers::testing
