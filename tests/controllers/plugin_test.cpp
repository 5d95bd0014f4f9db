// The ismc and mismc plugins as the engine sees them: loaded from the build tree's plugin folder,
// their defaults run through the engine's episode runner on the twsb plugin.
#include <gtest/gtest.h>

#include "tuner/episode.hpp"
#include "tuner/registry.hpp"
#include "tuner/scenario.hpp"

namespace tuner {
namespace {

TEST(ControllerPlugins, DefaultsCompleteTheStepAndSineEpisodesThroughTheEngine) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  const auto plant_factory = registry.plant("twsb");
  ASSERT_TRUE(plant_factory);
  const auto plant = plant_factory->create(default_values(plant_factory->parameters()));
  for (const char* name : {"ismc", "mismc"}) {
    const auto factory = registry.controller(name);
    ASSERT_TRUE(factory) << name;
    for (const char* scenario_name : {"step", "sine"}) {
      Scenario scenario = named_scenario(scenario_name, plant->shape());
      fit_to_plant(scenario, plant->shape(), scenario_name);
      scenario.terminal_limit = 0.5;  // twsb's default theta_fall
      auto controller =
          factory->create(default_values(factory->parameters()), {plant.get(), scenario.dt});
      const EpisodeResult result = run_episode(*plant, *controller, scenario);
      EXPECT_EQ(result.status, EpisodeStatus::completed)
          << name << " on " << scenario_name << ": " << result.message;
      EXPECT_LT(result.metrics.max_abs_watched, 0.5) << name << " on " << scenario_name;
    }
  }
}

}  // namespace
}  // namespace tuner
