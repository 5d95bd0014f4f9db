// The built plugins load through the registry under their exact names and run.
#include <gtest/gtest.h>

#include "benchmark_functions.hpp"
#include "tuner/registry.hpp"

namespace tuner::optimizers::testing {
namespace {

TEST(OptimizerPlugins, LoadByNameAndRunWithTheirDefaults) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  for (const char* name : {"mpso", "mcs", "pso", "cs", "cmaes", "de", "random"}) {
    SCOPED_TRACE(name);
    const auto factory = registry.optimizer(name);
    ASSERT_NE(factory, nullptr);
    auto optimizer = factory->create({cube(2, -5.12, 5.12),
                                      factory->default_population(),
                                      factory->default_iterations(),
                                      1,
                                      {}});
    const RunResult result = run_to_end(*optimizer, sphere);
    const std::size_t announced =
        factory->initial_evaluations(factory->default_population()) +
        factory->default_iterations() *
            factory->evaluations_per_iteration(factory->default_population());
    EXPECT_EQ(result.evaluations, announced);
    // The paper's budget gets well below the initial swarm's best (about 1 on this box).
    EXPECT_LT(result.best_cost, 0.1);
  }
}

}  // namespace
}  // namespace tuner::optimizers::testing
