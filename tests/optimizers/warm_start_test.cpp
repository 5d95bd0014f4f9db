// Warm start: every optimizer plugin in the build, bundled or added later, puts the engine's
// starting candidates (OptimizerSetup::initial) first in its first batch, in order.
#include <gtest/gtest.h>

#include <algorithm>

#include "benchmark_functions.hpp"
#include "tuner/registry.hpp"

namespace tuner::optimizers::testing {
namespace {

TEST(WarmStart, EveryOptimizerPluginEvaluatesTheStartingCandidatesFirst) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  std::vector<std::string> names;
  for (const auto& p : registry.plugins())
    if (p.info().kind == PluginKind::optimizer) names.push_back(p.info().name);
  // The bundled four at least; any other optimizer plugin of the build is held to the same.
  for (const char* bundled : {"mpso", "mcs", "pso", "cs"})
    EXPECT_NE(std::ranges::find(names, bundled), names.end()) << bundled;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const auto factory = registry.optimizer(name);
    OptimizerSetup setup{cube(3, -5.0, 5.0), factory->default_population(),
                         factory->default_iterations(), 7, default_values(factory->parameters())};
    setup.initial = Batch(2, 3);
    const double rows[2][3] = {{1.25, -2.5, 4.0}, {-5.0, 5.0, 0.125}};  // one on the box's edge
    for (std::size_t i = 0; i < 2; ++i) std::ranges::copy(rows[i], setup.initial.row(i).begin());
    const auto optimizer = factory->create(setup);
    ASSERT_NE(optimizer, nullptr);
    const Batch& first = optimizer->ask();
    ASSERT_GE(first.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(first.row(i)[j], rows[i][j]) << i << ',' << j;
    // The rest of the batch is the optimizer's own draw: not a copy of the starting rows.
    if (first.size() > 2) EXPECT_NE(first.row(2)[0], rows[0][0]);
  }
}

TEST(WarmStart, MoreStartingCandidatesThanThePopulationAreRefused) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  const auto factory = registry.optimizer("mpso");
  OptimizerSetup setup{cube(2, -1.0, 1.0), 3, 5, 3, default_values(factory->parameters())};
  setup.initial = Batch(4, 2);
  EXPECT_ANY_THROW(factory->create(setup));
}

}  // namespace
}  // namespace tuner::optimizers::testing
