// Each optimizer finds the minimum of sphere (5-D), Rosenbrock (2-D) and Rastrigin (2-D) within
// a stated budget, over seeds 1..10. Both the median and the worst seed are checked: the median
// says the optimizer works, the worst that no seed is far off (a run stuck in Rastrigin's nearest
// local minima, at 0.995, is allowed for the worst seed but not for the median).
//
// Thresholds: the values measured with these seeds (in the comments, x86-64 GCC Release) times a
// margin of about 100 for the median and 10 for the worst, so that a change of compiler or libm
// (which moves the last bits of exp and pow, and so the whole trajectory) does not fail the test,
// while a broken update (which leaves costs near the initial swarm's, 1e-1..1e1) does.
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

struct Expectation {
  const OptimizerFactory& factory;
  const Problem& problem;
  std::size_t iterations;  // at the factory's default population
  double median_below;
  double worst_below;
};

void expect_converges(const Expectation& e) {
  std::vector<double> best;
  std::size_t evaluations = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto optimizer = e.factory.create({cube(e.problem.dim, e.problem.low, e.problem.high),
                                       e.factory.default_population(),
                                       e.iterations,
                                       seed,
                                       {}});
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
  expect_converges({f, kSphere, 100, 1e-3, 1e-1});
  expect_converges({f, kRosenbrock, 100, 1e-3, 1e-1});
  expect_converges({f, kRastrigin, 100, 1e-3, 1.5});
}

TEST(Convergence, Pso) {
  const PsoFactory f;  // 30 particles x 100 iterations: 3030 evaluations
  expect_converges({f, kSphere, 100, 1e-3, 1e-1});
  expect_converges({f, kRosenbrock, 100, 1e-3, 1e-1});
  expect_converges({f, kRastrigin, 100, 1e-3, 1.5});
}

TEST(Convergence, Mcs) {
  const McsFactory f;  // 25 nests x 300 iterations x 2 rounds: 15025 evaluations
  expect_converges({f, kSphere, 300, 1e-3, 1e-1});
  expect_converges({f, kRosenbrock, 300, 1e-1, 1.0});
  expect_converges({f, kRastrigin, 300, 1e-3, 1.5});
}

TEST(Convergence, Cs) {
  const CsFactory f;  // 25 nests x 300 iterations x 2 rounds: 15025 evaluations
  expect_converges({f, kSphere, 300, 1e-3, 1e-1});
  expect_converges({f, kRosenbrock, 300, 1e-1, 1.0});
  expect_converges({f, kRastrigin, 300, 1e-3, 1.5});
}

}  // namespace
}  // namespace tuner::optimizers::testing
