// What every optimizer owes the engine: candidates inside the box, a pure function of the seed,
// the evaluations its factory announces, and refusals that name the bad option.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "benchmark_functions.hpp"
#include "optimizer_cases.hpp"
#include "tuner/error.hpp"
#include "tuner/swarm/random.hpp"

namespace tuner::optimizers::testing {
namespace {

class EveryOptimizer : public ::testing::TestWithParam<OptimizerCase> {
 protected:
  const OptimizerFactory& factory() const { return *GetParam().factory; }
};

// A box with a wide, a narrow and an off-origin dimension.
Box awkward_box() { return {{-1.0, 0.0, 5.0}, {1.0, 1e-3, 6.0}}; }

TEST_P(EveryOptimizer, EveryCandidateOfEveryAskIsInsideTheBox) {
  // Random costs, huge ones included (falls at 1e9..2e9, failures at 1e10), drive the swarm
  // everywhere; bound handling must keep every candidate inside.
  const Box box = awkward_box();
  auto optimizer = factory().create({box, 12, 200, 5, {}});
  swarm::Rng cost_rng(99);
  std::vector<double> costs;
  std::size_t asks = 0, evaluations = 0;
  while (!optimizer->finished()) {
    const Batch& batch = optimizer->ask();
    ++asks;
    evaluations += batch.size();
    for (std::size_t i = 0; i < batch.size(); ++i)
      for (std::size_t j = 0; j < box.dim(); ++j) {
        ASSERT_GE(batch.row(i)[j], box.lower[j]) << "ask " << asks << " candidate " << i;
        ASSERT_LE(batch.row(i)[j], box.upper[j]) << "ask " << asks << " candidate " << i;
      }
    costs.resize(batch.size());
    for (double& c : costs) {
      const double u = cost_rng.uniform01();
      c = u < 0.1 ? 1e10 : u < 0.3 ? 1e9 + 1e9 * cost_rng.uniform01() : 1e3 * cost_rng.uniform01();
    }
    optimizer->tell(costs);
  }
  EXPECT_GE(asks, GetParam().fixed_batch ? 201u : 2u);
  EXPECT_EQ(evaluations,
            factory().initial_evaluations(12) + 200 * factory().evaluations_per_iteration(12));
}

std::vector<double> all_candidates(const OptimizerFactory& factory, std::uint64_t seed) {
  auto optimizer = factory.create({cube(3, -2, 2), 8, 10, seed, {}});
  std::vector<double> out;
  std::vector<double> costs;
  while (!optimizer->finished()) {
    const Batch& batch = optimizer->ask();
    costs.clear();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      out.insert(out.end(), batch.row(i).begin(), batch.row(i).end());
      costs.push_back(rastrigin(batch.row(i)));
    }
    optimizer->tell(costs);
  }
  return out;
}

TEST_P(EveryOptimizer, SameSeedGivesTheSameCandidatesAnotherSeedOthers) {
  const std::vector<double> first = all_candidates(factory(), 1234);
  EXPECT_EQ(first, all_candidates(factory(), 1234));
  const std::vector<double> other = all_candidates(factory(), 1235);
  ASSERT_EQ(first.size(), other.size());
  std::size_t equal = 0;
  for (std::size_t k = 0; k < first.size(); ++k) equal += first[k] == other[k];
  EXPECT_LT(equal, first.size() / 10);  // clamped components may coincide, little else
}

TEST_P(EveryOptimizer, SpendsTheEvaluationsItsFactoryAnnounces) {
  // Equal costs: CMA-ES meets its tolfun criterion and restarts with a doubled population, so
  // the run with 13 iterations exercises a batch that grows and a last one cut to the budget.
  for (std::size_t requested : {2u, 7u, 25u}) {
    const std::size_t population = std::max(requested, GetParam().min_population);
    for (std::size_t iterations : {1u, 13u, 40u}) {
      SCOPED_TRACE(std::to_string(population) + " x " + std::to_string(iterations));
      auto optimizer = factory().create({cube(2, -1, 1), population, iterations, 3, {}});
      std::size_t asked = 0;
      std::size_t last_iteration = 0;
      std::size_t initial = 0;
      bool initial_done = false;
      bool batch_changed = false;
      while (!optimizer->finished()) {
        const Batch& batch = optimizer->ask();
        if (GetParam().fixed_batch || !initial_done) EXPECT_EQ(batch.size(), population);
        batch_changed = batch_changed || batch.size() != population;
        EXPECT_EQ(batch.dim(), 2u);
        asked += batch.size();
        optimizer->tell(std::vector<double>(batch.size(), 1.0));
        if (!initial_done) {
          initial = asked;
          initial_done = true;
          EXPECT_EQ(optimizer->iteration(), 0u);
        } else if (optimizer->iteration() != last_iteration) {
          EXPECT_EQ(optimizer->iteration(), last_iteration + 1);
          // Each completed iteration has spent exactly its announced evaluations.
          if (!batch_changed)
            EXPECT_EQ(asked, initial + optimizer->iteration() *
                                           factory().evaluations_per_iteration(population));
          last_iteration = optimizer->iteration();
        }
      }
      EXPECT_EQ(initial, factory().initial_evaluations(population));
      EXPECT_EQ(optimizer->iteration(), optimizer->total_iterations());
      if (GetParam().fixed_batch) {
        EXPECT_EQ(optimizer->iteration(), iterations);
      } else {
        // Larger generations after a restart: fewer of them for the same evaluations.
        EXPECT_LE(optimizer->iteration(), iterations);
        EXPECT_EQ(optimizer->iteration() < iterations, batch_changed);
      }
      // The whole run spends what the factory announces, restarts or not.
      EXPECT_EQ(asked, factory().initial_evaluations(population) +
                           iterations * factory().evaluations_per_iteration(population));
    }
  }
}

TEST_P(EveryOptimizer, DefaultOptionsAreAcceptedEmptyOrExplicit) {
  const std::vector<double> defaults = default_values(factory().parameters());
  EXPECT_NO_THROW(factory().create({cube(2, -1, 1), 5, 3, 1, defaults}));
  EXPECT_NO_THROW(factory().create({cube(2, -1, 1), 5, 3, 1, {}}));
  for (const ParameterSpec& p : factory().parameters()) {
    EXPECT_GE(p.default_value, p.lower) << p.name;
    EXPECT_LE(p.default_value, p.upper) << p.name;
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
}

std::string refusal(const OptimizerFactory& factory, const OptimizerSetup& setup) {
  try {
    factory.create(setup);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST_P(EveryOptimizer, RefusesABadSetupWithAMessageThatSaysWhy) {
  const std::string name = GetParam().name;
  const Box box = cube(2, -1, 1);
  EXPECT_NE(refusal(factory(), {box, 1, 5, 1, {}}).find("population"), std::string::npos);
  EXPECT_NE(refusal(factory(), {box, 5, 0, 1, {}}).find("iterations"), std::string::npos);
  EXPECT_NE(refusal(factory(), {{{0.0}, {}}, 5, 5, 1, {}}).find("bound"), std::string::npos);
  EXPECT_NE(refusal(factory(), {{{1.0}, {0.0}}, 5, 5, 1, {}}).find("dimension 0"),
            std::string::npos);
  // One option value more than the optimizer has.
  const std::vector<double> too_many(factory().parameters().size() + 1, 1.0);
  EXPECT_NE(refusal(factory(), {box, 5, 5, 1, too_many}).find("expected"), std::string::npos);
  EXPECT_EQ(refusal(factory(), {box, 5, 5, 1, {}}), "(accepted)");
  // Every message says which optimizer refused.
  EXPECT_EQ(refusal(factory(), {box, 1, 5, 1, {}}).rfind(name + ": ", 0), 0u);
}

TEST_P(EveryOptimizer, RefusesEachOptionOutsideItsRangeNamingIt) {
  const ParameterList params = factory().parameters();
  for (std::size_t k = 0; k < params.size(); ++k) {
    for (double bad : {params[k].lower - 1.0, params[k].upper + 1.0}) {
      std::vector<double> values = default_values(params);
      values[k] = bad;
      const std::string message = refusal(factory(), {cube(2, -1, 1), 5, 5, 1, values});
      EXPECT_NE(message.find(params[k].name + " = "), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST_P(EveryOptimizer, RefusesAWarmStartThatDoesNotFit) {
  const std::string name = GetParam().name;
  const Box box = cube(2, -1, 1);
  OptimizerSetup setup{box, 5, 5, 1, {}};
  setup.initial = Batch(6, 2);
  EXPECT_NE(refusal(factory(), setup).find("more than the population of 5"), std::string::npos);
  setup.initial = Batch(1, 3);
  EXPECT_NE(refusal(factory(), setup).find("3 values per candidate"), std::string::npos);
  setup.initial = Batch(2, 2);
  setup.initial.row(1)[0] = 1.5;
  EXPECT_EQ(refusal(factory(), setup).rfind(name + ": warm-start candidate 1 has 1.5 outside", 0),
            0u);
  setup.initial.row(1)[0] = 1.0;  // on the bound: inside
  EXPECT_EQ(refusal(factory(), setup), "(accepted)");
}

INSTANTIATE_TEST_SUITE_P(Optimizers, EveryOptimizer, ::testing::ValuesIn(all_optimizers()),
                         case_name);

// The optimizers that honour the warm start put its rows, in order and unchanged, first in their
// first batch, and the rest of that batch still depends on the seed.
class WarmStartOptimizer : public EveryOptimizer {};

std::vector<OptimizerCase> warm_start_optimizers() {
  std::vector<OptimizerCase> out;
  for (const OptimizerCase& c : all_optimizers())
    if (c.warm_start) out.push_back(c);
  return out;
}

TEST_P(WarmStartOptimizer, PutsTheWarmStartRowsFirstInTheFirstBatch) {
  const Box box = awkward_box();
  const std::vector<std::vector<double>> rows{
      {0.25, 1e-3, 5.5}, {-1.0, 0.0, 6.0}, {0.0, 5e-4, 5.0}};
  for (std::size_t count = 1; count <= rows.size(); ++count) {
    OptimizerSetup setup{box, 8, 3, 11, {}};
    setup.initial = Batch(count, box.dim());
    for (std::size_t i = 0; i < count; ++i)
      std::ranges::copy(rows[i], setup.initial.row(i).begin());
    auto optimizer = factory().create(setup);
    const Batch first = optimizer->ask();
    ASSERT_EQ(first.size(), 8u);
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = 0; j < box.dim(); ++j)
        EXPECT_EQ(first.row(i)[j], rows[i][j]) << count << " rows, row " << i;
    // The row after them is the optimizer's own, not another copy.
    EXPECT_NE(std::vector<double>(first.row(count).begin(), first.row(count).end()),
              std::vector<double>(first.row(count - 1).begin(), first.row(count - 1).end()));
    setup.seed = 12;
    const Batch other = factory().create(setup)->ask();
    EXPECT_NE(other.row(count)[0], first.row(count)[0]);
  }
}

TEST_P(WarmStartOptimizer, AWarmStartAsLargeAsThePopulationIsTheWholeFirstBatch) {
  const Box box = cube(2, -1, 1);
  OptimizerSetup setup{box, 5, 2, 3, {}};
  setup.initial = Batch(5, 2);
  for (std::size_t i = 0; i < 5; ++i) setup.initial.row(i)[0] = 0.1 * static_cast<double>(i);
  auto optimizer = factory().create(setup);
  const Batch& first = optimizer->ask();
  ASSERT_EQ(first.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(first.row(i)[0], 0.1 * static_cast<double>(i));
    EXPECT_EQ(first.row(i)[1], 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Optimizers, WarmStartOptimizer,
                         ::testing::ValuesIn(warm_start_optimizers()), case_name);

TEST(OptionRules, CrossChecksNameTheOption) {
  const Box box = cube(2, -1, 1);
  EXPECT_NE(refusal(MpsoFactory(), {box, 5, 5, 1, {0.4, 0.9, 0.1}}).find("w_min"),
            std::string::npos);
  EXPECT_NE(refusal(McsFactory(), {box, 5, 5, 1, {0.01, 0.25, 0.3, 0.5}}).find("w_min"),
            std::string::npos);
  EXPECT_NE(refusal(PsoFactory(), {box, 5, 5, 1, {0.5, 0.9, 0.4, 2, 2, 0.2, 0.1}}).find("variant"),
            std::string::npos);
  EXPECT_NE(refusal(CsFactory(), {box, 5, 5, 1, {0.25, 0.01, 2.5}}).find("beta"),
            std::string::npos);
  EXPECT_NE(refusal(DeFactory(), {box, 5, 5, 1, {0.5, 0.5, 0.9, 0, 0, 0, 0, 0.1}})
                .find("variant = 0.5 must be"),
            std::string::npos);
  EXPECT_NE(refusal(DeFactory(), {box, 5, 5, 1, {0, 0.5, 0.9, 0.5, 0, 0, 0, 0.1}})
                .find("crossover = 0.5"),
            std::string::npos);
  EXPECT_NE(refusal(DeFactory(), {box, 5, 5, 1, {0, 0.5, 0.9, 0, 0, 0, 0.5, 0.1}})
                .find("mutation = 0.5 must be"),
            std::string::npos);
  EXPECT_NE(
      refusal(CmaesFactory(), {box, 5, 5, 1, {0.3, 0.5, 2, 1e-12, 1e-12, 1e14, 1e-5, 0, 0, 1, 0}})
          .find("restarts = 0.5 must be"),
      std::string::npos);
  EXPECT_NE(
      refusal(CmaesFactory(), {box, 5, 5, 1, {0.3, 1, 2, 1e-12, 1e-12, 1e14, 1e-5, 0.5, 0, 1, 0}})
          .find("start = 0.5 must be"),
      std::string::npos);
  EXPECT_NE(
      refusal(CmaesFactory(), {box, 5, 5, 1, {0.3, 1, 2, 1e-12, 1e-12, 1e14, 1e-5, 0, 0.5, 1, 0}})
          .find("restart_mean = 0.5 must be"),
      std::string::npos);
  EXPECT_NE(
      refusal(CmaesFactory(), {box, 5, 5, 1, {0.3, 1, 2, 1e-12, 1e-12, 1e14, 1e-5, 0, 0, 1, 0.5}})
          .find("active = 0.5 must be"),
      std::string::npos);
  EXPECT_EQ(refusal(DeFactory(), {box, 3, 5, 1, {}}),
            "de: population 3 is too small (DE/rand/1 needs at least 4)");
  std::string error;
  EXPECT_FALSE(CsOptions::table().is_valid(CsOptions{.pa = 1.5}, &error));
  EXPECT_EQ(error.rfind("pa = 1.5", 0), 0u) << error;
  EXPECT_TRUE(CsOptions::table().is_valid(CsOptions{}, &error));
}

}  // namespace
}  // namespace tuner::optimizers::testing
