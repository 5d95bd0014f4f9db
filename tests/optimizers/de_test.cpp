// Differential evolution: the DE/rand/1/bin trial, the selection, the bound handling and jDE's
// self-adaptation, each checked on what one generation produces.
#include "de/de.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tuner::optimizers
