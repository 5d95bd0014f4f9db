// Differential evolution: the DE/rand/1/bin trial, the selection, the bound handling and jDE's
// self-adaptation, each checked on what one generation produces.
#include "de/de.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "benchmark_functions.hpp"

namespace tuner::optimizers {
namespace {

using testing::cube;

std::vector<double> row(const Batch& b, std::size_t i) {
  return {b.row(i).begin(), b.row(i).end()};
}
std::vector<double> member(const De& de, std::size_t i) {
  return {de.member(i).begin(), de.member(i).end()};
}

std::vector<double> sphere_costs(const Batch& b) {
  std::vector<double> costs(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) costs[i] = testing::sphere(b.row(i));
  return costs;
}

TEST(De, WithCrZeroATrialDiffersFromItsTargetInExactlyOneComponent) {
  // Binomial crossover always takes component j_rand from the mutant, the others with
  // probability CR.
  De de({cube(6, -1, 1), 10, 5, 3, {}}, {.variant = 0, .F = 0.5, .CR = 0.0});
  de.tell(sphere_costs(de.ask()));
  const Batch trials = de.ask();
  for (std::size_t i = 0; i < trials.size(); ++i) {
    std::size_t differing = 0;
    for (std::size_t j = 0; j < 6; ++j) differing += trials.row(i)[j] != de.member(i)[j];
    EXPECT_EQ(differing, 1u) << "trial " << i;
  }
}

TEST(De, WithFZeroAndCrOneATrialIsAnotherMember) {
  // v = x_r1 + 0 (x_r2 - x_r3) = x_r1, and CR = 1 takes all of it: r1 must never be the target.
  De de({cube(3, -1, 1), 6, 5, 4, {}}, {.variant = 0, .F = 0.0, .CR = 1.0});
  de.tell(sphere_costs(de.ask()));
  const Batch trials = de.ask();
  std::vector<std::size_t> used(6, 0);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    std::size_t source = 6;
    for (std::size_t k = 0; k < 6; ++k)
      if (row(trials, i) == member(de, k)) source = k;
    ASSERT_LT(source, 6u) << "trial " << i << " is no member";
    EXPECT_NE(source, i);
    ++used[source];
  }
}

TEST(De, ATrialReplacesItsTargetWhenItsCostIsLowerOrEqual) {
  De de({cube(2, -1, 1), 6, 5, 5, {}}, {});
  de.tell(std::vector<double>(6, 1.0));
  const Batch trials = de.ask();
  const std::vector<double> costs{0.5, 1.0, 1.5, 0.5, 1.0, 1.5};
  std::vector<std::vector<double>> before;
  for (std::size_t i = 0; i < 6; ++i) before.push_back(member(de, i));
  de.tell(costs);
  for (std::size_t i = 0; i < 6; ++i) {
    const bool replaced = costs[i] <= 1.0;
    EXPECT_EQ(member(de, i), replaced ? row(trials, i) : before[i]) << i;
    EXPECT_EQ(de.member_cost(i), replaced ? costs[i] : 1.0) << i;
  }
  EXPECT_EQ(de.iteration(), 1u);
}

TEST(De, AComponentPastABoundLandsHalfwayBetweenTheTargetAndTheBound) {
  // F = 2 throws most mutants out of the unit cube. Clamping would put components exactly on
  // the bounds; the midpoint rule never does (the targets are strictly inside: uniform in
  // [0, 1), and a midpoint of an inside point and a bound is inside).
  De de({cube(4, 0, 1), 20, 30, 6, {}}, {.variant = 0, .F = 2.0, .CR = 1.0});
  std::size_t components = 0, on_bound = 0;
  while (!de.finished()) {
    const Batch& b = de.ask();
    for (std::size_t i = 0; i < b.size(); ++i)
      for (double v : b.row(i)) {
        ++components;
        on_bound += v == 0.0 || v == 1.0;
      }
    de.tell(sphere_costs(b));
  }
  EXPECT_EQ(on_bound, 0u) << "of " << components;
}

TEST(De, JdeAdaptsEachMembersFAndCrWithinTheirRanges) {
  De jde({cube(5, -5, 5), 20, 40, 7, {}}, {.variant = 1, .F = 0.5, .CR = 0.9});
  De plain({cube(5, -5, 5), 20, 40, 7, {}}, {.variant = 0, .F = 0.5, .CR = 0.9});
  for (De* de : {&jde, &plain})
    while (!de->finished()) de->tell(sphere_costs(de->ask()));
  std::size_t changed_F = 0, changed_CR = 0;
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_GE(jde.member_F(i), kJdeFLower);
    EXPECT_LE(jde.member_F(i), kJdeFLower + kJdeFRange);
    EXPECT_GE(jde.member_CR(i), 0.0);
    EXPECT_LE(jde.member_CR(i), 1.0);
    changed_F += jde.member_F(i) != 0.5;
    changed_CR += jde.member_CR(i) != 0.9;
    EXPECT_EQ(plain.member_F(i), 0.5);
    EXPECT_EQ(plain.member_CR(i), 0.9);
  }
  // tau = 0.1 over 40 generations: most members have adopted a new value by now (measured: 13
  // and more of 20; a jDE that never adapts leaves all 20 at 0.5 and 0.9).
  EXPECT_GE(changed_F, 10u);
  EXPECT_GE(changed_CR, 10u);
}

// The indices where a trial differs from its target.
std::vector<std::size_t> changed(const Batch& trials, const De& de, std::size_t i) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < trials.dim(); ++j)
    if (trials.row(i)[j] != de.member(i)[j]) out.push_back(j);
  return out;
}

TEST(De, ExponentialCrossoverChangesOneCyclicRunOfConsecutiveComponents) {
  // From a random start j, components j, j+1, ... (mod n) while U < CR: the changed set is one
  // run, cyclically; binomial crossover at the same CR scatters its components.
  const std::size_t n = 8, np = 40;
  De exp({cube(n, -1, 1), np, 5, 3, {}}, {.variant = 0, .F = 0.5, .CR = 0.6, .crossover = 1});
  De bin({cube(n, -1, 1), np, 5, 3, {}}, {.variant = 0, .F = 0.5, .CR = 0.6, .crossover = 0});
  std::size_t scattered_bin = 0, lengths = 0;
  for (De* de : {&exp, &bin}) {
    de->tell(sphere_costs(de->ask()));
    const Batch trials = de->ask();
    for (std::size_t i = 0; i < np; ++i) {
      const std::vector<std::size_t> c = changed(trials, *de, i);
      ASSERT_FALSE(c.empty());
      // One cyclic run: at most one gap between consecutive changed indices (mod n).
      std::size_t gaps = 0;
      for (std::size_t k = 0; k < c.size(); ++k) gaps += (c[(k + 1) % c.size()] + n - c[k]) % n > 1;
      if (de == &exp) {
        EXPECT_LE(gaps, 1u) << "trial " << i;
        lengths += c.size();
      } else {
        scattered_bin += gaps > 1;
      }
    }
  }
  // Mean run length (1 - CR^n) / (1 - CR) = 2.4 for CR = 0.6: some 96 of 40 trials.
  EXPECT_GT(lengths, 60u);
  EXPECT_LT(lengths, 140u);
  EXPECT_GT(scattered_bin, 10u);
}

TEST(De, ARedrawnComponentLandsAnywhereInTheBoxNotHalfwayToTheBound) {
  // F = 2 throws most mutants out of the unit cube. The midpoint rule puts such a component
  // exactly halfway between the target's and the bound; a uniform redraw anywhere in [0, 1].
  std::size_t halfway[2] = {0, 0}, out_of_box = 0;
  for (int bounds : {0, 1}) {
    De de({cube(4, 0, 1), 20, 30, 6, {}},
          {.variant = 0, .F = 2.0, .CR = 1.0, .bounds = static_cast<double>(bounds)});
    de.tell(sphere_costs(de.ask()));
    const Batch trials = de.ask();
    for (std::size_t i = 0; i < trials.size(); ++i)
      for (std::size_t j = 0; j < 4; ++j) {
        const double t = trials.row(i)[j], x = de.member(i)[j];
        out_of_box += t < 0.0 || t > 1.0;
        // Halfway to a bound: t is (x + 0) / 2 or (x + 1) / 2 exactly.
        halfway[bounds] += t == 0.5 * x || t == 0.5 * (x + 1.0);
      }
  }
  EXPECT_EQ(out_of_box, 0u);
  EXPECT_GT(halfway[0], 30u);  // most of the 80 components are repaired halfway
  EXPECT_EQ(halfway[1], 0u);   // none with a redraw
}

TEST(De, Variant2DrawsEachMembersInitialFAndCr) {
  // pagmo2's sade starts jDE from F_i uniform in [0.1, 1] and CR_i uniform in [0, 1]; variant 1
  // from the options' F and CR.
  const De drawn({cube(3, -1, 1), 20, 5, 9, {}}, {.variant = 2, .F = 0.5, .CR = 0.9});
  const De given({cube(3, -1, 1), 20, 5, 9, {}}, {.variant = 1, .F = 0.5, .CR = 0.9});
  double low_F = 1.0, high_F = 0.0, low_CR = 1.0, high_CR = 0.0;
  for (std::size_t i = 0; i < 20; ++i) {
    low_F = std::min(low_F, drawn.member_F(i));
    high_F = std::max(high_F, drawn.member_F(i));
    low_CR = std::min(low_CR, drawn.member_CR(i));
    high_CR = std::max(high_CR, drawn.member_CR(i));
    EXPECT_EQ(given.member_F(i), 0.5);
    EXPECT_EQ(given.member_CR(i), 0.9);
  }
  EXPECT_GE(low_F, kJdeFLower);
  EXPECT_LE(high_F, kJdeFLower + kJdeFRange);
  EXPECT_GT(high_F - low_F, 0.5);  // 20 uniform draws span most of the range
  EXPECT_GE(low_CR, 0.0);
  EXPECT_LE(high_CR, 1.0);
  EXPECT_GT(high_CR - low_CR, 0.5);
}

// The median over seeds 1..9 of the best cost of `options` on `f` over `box`.
double median_best(const DeOptions& options, const testing::Objective& f, const Box& box,
                   std::size_t population, std::size_t iterations) {
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 9; ++seed) {
    De de({box, population, iterations, seed, {}}, options);
    best.push_back(testing::run_to_end(de, f).best_cost);
  }
  std::ranges::nth_element(best, best.begin() + 4);
  return best[4];
}

TEST(De, JdeAsPagmosSadeRunsItBeatsDeRand1BinOnRastrigin) {
  // Rastrigin in 8-D over [-5.12, 5.12], 30 x 200 evaluations: jDE with exponential crossover,
  // redraws at the bounds and drawn F_i, CR_i (the `jde` configuration of docs/tuning.md part c)
  // ends lower than DE/rand/1/bin at F = 0.5, CR = 0.9, whose population converges onto local
  // minima.
  const Box box = cube(8, -5.12, 5.12);
  const double plain = median_best({}, testing::rastrigin, box, 30, 200);
  const double jde =
      median_best({.variant = 2, .crossover = 1, .bounds = 1}, testing::rastrigin, box, 30, 200);
  EXPECT_LT(jde, 0.5 * plain) << "jde " << jde << ", de " << plain;
}

TEST(De, TheSameSeedGivesTheSameRunInEveryMode) {
  for (const DeOptions& o : {DeOptions{.variant = 2, .crossover = 1, .bounds = 1},
                             DeOptions{.variant = 1, .crossover = 1}, DeOptions{.bounds = 1}}) {
    De a({cube(5, -3, 3), 12, 20, 4, {}}, o), b({cube(5, -3, 3), 12, 20, 4, {}}, o);
    const auto ra = testing::run_to_end(a, testing::rastrigin);
    const auto rb = testing::run_to_end(b, testing::rastrigin);
    EXPECT_EQ(ra.best_cost, rb.best_cost);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(member(a, i), member(b, i));
  }
}

TEST(De, ACurrentToPbestTrialIsTheTargetPulledTowardsOneOfTheBestPlusADifference) {
  // v = x_i + F (x_p - x_i) + F (x_r1 - x_r2), x_p among the best ceil(0.25 * 8) = 2: every trial
  // (CR = 1 takes all of v) is that sum for some such p, r1 != i and r2 != i. A warm-start
  // population near the centre of a wide box keeps every v inside it (no bound repair), at
  // irregular points so that no other combination gives the same sum.
  const std::size_t np = 8, n = 3;
  Batch start(np, n);
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = 0; j < n; ++j)
      start.row(i)[j] =
          0.05 * std::sin(1.7 * static_cast<double>(i) + 0.9 * static_cast<double>(j * j + 1));
  const double F = 0.7;
  De de({cube(n, -10, 10), np, 5, 2, {}, start},
        {.variant = 0, .F = F, .CR = 1.0, .mutation = 1, .pbest = 0.25});
  const std::vector<double> costs = sphere_costs(de.ask());
  de.tell(costs);
  std::vector<std::size_t> by_cost(np);
  for (std::size_t i = 0; i < np; ++i) by_cost[i] = i;
  std::ranges::stable_sort(by_cost,
                           [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
  const Batch trials = de.ask();
  for (std::size_t i = 0; i < np; ++i) {
    bool explained = false;
    for (std::size_t p : {by_cost[0], by_cost[1]})
      for (std::size_t r1 = 0; r1 < np; ++r1)
        for (std::size_t r2 = 0; r2 < np; ++r2) {
          if (r1 == i || r2 == i) continue;
          bool all = true;
          for (std::size_t j = 0; j < n; ++j) {
            const double x = de.member(i)[j];
            const double v =
                x + F * (de.member(p)[j] - x) + F * (de.member(r1)[j] - de.member(r2)[j]);
            all = all && std::abs(trials.row(i)[j] - v) < 1e-12;
          }
          explained = explained || all;
        }
    EXPECT_TRUE(explained) << "trial " << i;
  }
}

TEST(De, CurrentToPbestArchivesReplacedTargetsUpToThePopulationSize) {
  De de({cube(4, -1, 1), 10, 60, 3, {}}, {.variant = 2, .mutation = 1});
  de.tell(sphere_costs(de.ask()));
  EXPECT_EQ(de.archive_size(), 0u);
  de.tell(sphere_costs(de.ask()));
  const std::size_t after_one = de.archive_size();
  EXPECT_GT(after_one, 0u);  // some of 10 trials beat their target in the first generation
  while (!de.finished()) de.tell(sphere_costs(de.ask()));
  EXPECT_EQ(de.archive_size(), 10u);  // full, and never past the population size
  De plain({cube(4, -1, 1), 10, 60, 3, {}}, {.variant = 2});
  while (!plain.finished()) plain.tell(sphere_costs(plain.ask()));
  EXPECT_EQ(plain.archive_size(), 0u);
}

TEST(De, CurrentToPbestConvergesFasterThanRand1OnTheSphere) {
  // The pull towards the best few is JADE's point: on a unimodal function, at the same budget
  // (20 x 60 in 10-D), a median best several times lower than rand/1's (measured: 0.0095 against
  // 0.075).
  const Box box = cube(10, -5, 5);
  const double rand1 = median_best({.variant = 2}, testing::sphere, box, 20, 60);
  const double to_pbest = median_best({.variant = 2, .mutation = 1}, testing::sphere, box, 20, 60);
  EXPECT_LT(to_pbest, 0.25 * rand1) << "current-to-pbest " << to_pbest << ", rand/1 " << rand1;
}

TEST(De, ARestartRedrawsAllButTheBestOnlyOnceTheSpreadFallsBelowTheTolerance) {
  // On the sphere the population contracts onto the origin; with restart_tol = 0.05 the batch
  // after a generation whose spread is below 0.05 is a redrawn population (all but the best
  // uniform in the box, the best kept), and after any other generation it is trials.
  const double tol = 0.05;
  De de({cube(4, -1, 1), 12, 200, 5, {}}, {.variant = 2, .restart_tol = tol});
  de.tell(sphere_costs(de.ask()));
  std::size_t restarts = 0, generations_without = 0;
  while (!de.finished()) {
    const bool collapsed = de.spread() < tol;
    std::size_t best = 0;
    for (std::size_t i = 1; i < 12; ++i)
      if (de.member_cost(i) < de.member_cost(best)) best = i;
    const std::vector<double> best_row = member(de, best);
    const Batch batch = de.ask();
    EXPECT_EQ(de.restarts(), restarts + (collapsed ? 1 : 0)) << "iteration " << de.iteration();
    if (collapsed) {
      ++restarts;
      EXPECT_EQ(row(batch, best), best_row);
      // The others are fresh uniform draws: their spread is most of the box again.
      Batch others(11, 4);
      for (std::size_t i = 0, k = 0; i < 12; ++i)
        if (i != best) std::ranges::copy(batch.row(i), others.row(k++).begin());
      double widest = 0.0;
      for (std::size_t j = 0; j < 4; ++j) {
        double lo = 1.0, hi = -1.0;
        for (std::size_t i = 0; i < 11; ++i) {
          lo = std::min(lo, others.row(i)[j]);
          hi = std::max(hi, others.row(i)[j]);
        }
        widest = std::max(widest, (hi - lo) / 2.0);
      }
      EXPECT_GT(widest, 0.5);
    } else {
      ++generations_without;
    }
    de.tell(sphere_costs(batch));
    if (collapsed) {
      // The kept best is still a member with its cost: the population's best did not get worse.
      double lowest = de.member_cost(0);
      for (std::size_t i = 1; i < 12; ++i) lowest = std::min(lowest, de.member_cost(i));
      EXPECT_LE(lowest, testing::sphere(best_row));
    }
  }
  // 200 generations of 12 on a 4-D sphere collapse the population several times, each after a
  // stretch of ordinary generations (a tolerance never met would give 0, one met always 200).
  EXPECT_GE(restarts, 2u);
  EXPECT_GT(generations_without, 10 * restarts);
}

TEST(De, RestartsOffGiveExactlyTheRunWithoutTheOption) {
  // restart_tol = 0 (the default) never restarts and draws nothing extra.
  const DeOptions plain{.variant = 2, .crossover = 1, .bounds = 1};
  DeOptions off = plain;
  off.restart_tol = 0.0;
  De a({cube(5, -3, 3), 12, 300, 4, {}}, plain), b({cube(5, -3, 3), 12, 300, 4, {}}, off);
  EXPECT_EQ(testing::run_to_end(a, testing::sphere).best_cost,
            testing::run_to_end(b, testing::sphere).best_cost);
  EXPECT_EQ(b.restarts(), 0u);
  EXPECT_LT(b.spread(), 1e-3);  // it had collapsed: a restart rule would have fired
}

TEST(De, RestartsFindTheNarrowBasinOfATwoBasinFunctionMoreOften) {
  // Minimum 0 in a narrow well at (0.8, ..., 0.8), a wide bowl with minimum 0.5 at -0.5: a
  // population that converges into the bowl stays there; restarts draw fresh members, some in
  // the well. Over 9 seeds, more runs with restarts end at the global minimum.
  const testing::Objective two_basins = [](std::span<const double> x) {
    double wide = 0.0, narrow = 0.0;
    for (double xi : x) {
      wide += (xi + 0.5) * (xi + 0.5);
      narrow += (xi - 0.8) * (xi - 0.8);
    }
    return std::min(0.5 + wide, narrow < 0.04 ? 25.0 * narrow : 1e9);
  };
  std::size_t found[2] = {0, 0};
  for (int with : {0, 1})
    for (std::uint64_t seed = 1; seed <= 9; ++seed) {
      De de({cube(3, -1, 1), 10, 300, seed, {}},
            {.variant = 2, .crossover = 1, .bounds = 1, .restart_tol = with ? 0.05 : 0.0});
      found[with] += testing::run_to_end(de, two_basins).best_cost < 0.01;
    }
  EXPECT_GT(found[1], found[0] + 2) << "with " << found[1] << ", without " << found[0];
}

}  // namespace
}  // namespace tuner::optimizers
