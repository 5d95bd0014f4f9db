// The FMU plants against the native plant and the model's equations: the twsb FMU built from
// C (tests/fmu/models/twsb.c) for Model Exchange follows the native twsb plant to 1e-9 under the
// same closed loop; for Co-Simulation (its own explicit midpoint rule) to the step's second
// order; the mass-spring-damper's linearization is its equations' A and B.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "tuner/episode.hpp"
#include "tuner/error.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/registry.hpp"

namespace tuner {
namespace {

const std::string kFmuDir = TUNER_TEST_FMU_DIR;

// A stabilizing full-state feedback, the same for both plants: u = -K s.
class FixedFeedback final : public Controller {
 public:
  explicit FixedFeedback(State k) : k_(k) {}
  double update(double, const State& s, const Reference&) override {
    double u = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) u -= k_[i] * s[i];
    return u;
  }

 private:
  State k_;
};

class Recorder final : public TrajectorySink {
 public:
  void record(double, const State& s, double, const Reference&, double) override {
    states.push_back(s);
  }
  std::vector<State> states;
};

// A card for the twsb FMUs, written beside a copy of the FMU in a fresh folder.
std::string twsb_with_card(const std::string& fmu, const std::string& folder) {
  std::filesystem::create_directories(folder);
  const std::string copy = folder + "/" + fmu;
  std::filesystem::copy_file(kFmuDir + "/" + fmu, copy,
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(copy + ".json")
      << R"({"input": "Va", "tracked": "x", "terminal_windows": [{"state": "theta", )"
         R"("lower": -0.5, "upper": 0.5, "verb": "fell"}]})";
  return copy;
}

struct EpisodeRun {
  std::vector<State> states;
  EpisodeResult result;
};

EpisodeRun closed_loop(const PluginRegistry& registry, const std::string& plant_name, double dt) {
  const auto factory = registry.plant(plant_name);
  const auto plant = make_plant(factory, default_values(factory->parameters()));
  // LQR gains of the native robot (any stabilizing gain would do): the same for every run.
  static const State gain = [&] {
    const auto twsb = registry.plant("twsb");
    const auto native = make_plant(twsb, default_values(twsb->parameters()));
    return diagonal_lqr_gain(operating_point_linearization(*native), State{100, 10, 1, 1}, 0.1);
  }();
  FixedFeedback controller(gain);
  Scenario scenario;
  scenario.duration = 3.0;
  scenario.dt = dt;
  scenario.initial = State{0.0, 0.0, 0.1, 0.0};
  scenario.terminal_limit = 0.5;
  Recorder recorder;
  EpisodeRun run;
  run.result = run_episode(*plant, controller, scenario, &recorder);
  run.states = recorder.states;
  return run;
}

double max_difference(const EpisodeRun& a, const EpisodeRun& b) {
  EXPECT_EQ(a.states.size(), b.states.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.states.size(), b.states.size()); ++k)
    for (std::size_t i = 0; i < 4; ++i)
      worst = std::max(worst, std::abs(a.states[k][i] - b.states[k][i]));
  return worst;
}

PluginRegistry test_registry() { return PluginRegistry({TUNER_TEST_PLUGIN_DIR}); }

TEST(FmuPlant, TwsbModelExchangeFollowsTheNativePlantTo1e9) {
  const PluginRegistry registry = test_registry();
  const std::string fmu = twsb_with_card("twsb-me.fmu", TUNER_TEST_BINARY_DIR "/me-run");
  const EpisodeRun native = closed_loop(registry, "twsb", 1e-3);
  const EpisodeRun me = closed_loop(registry, fmu, 1e-3);
  ASSERT_EQ(native.result.status, EpisodeStatus::completed);
  ASSERT_EQ(me.result.status, EpisodeStatus::completed) << me.result.message;
  // The response is not trivial: the robot leans back and moves.
  EXPECT_GT(std::abs(native.states.back()[0]), 1e-3);
  EXPECT_LT(max_difference(native, me), 1e-9);
}

TEST(FmuPlant, TwsbCoSimulationConvergesAtItsSecondOrder) {
  const PluginRegistry registry = test_registry();
  const std::string fmu = twsb_with_card("twsb-cs.fmu", TUNER_TEST_BINARY_DIR "/cs-run");
  // The native RK4 is exact to ~dt^4; the FMU's midpoint rule errs by ~dt^2.
  const double coarse =
      max_difference(closed_loop(registry, "twsb", 2e-3), closed_loop(registry, fmu, 2e-3));
  const double fine =
      max_difference(closed_loop(registry, "twsb", 1e-3), closed_loop(registry, fmu, 1e-3));
  EXPECT_GT(coarse, 1e-9);  // a different method: not the same bits
  EXPECT_LT(coarse, 1e-3);
  EXPECT_NEAR(coarse / fine, 4.0, 0.6);  // halving the step quarters the error
}

TEST(FmuPlant, MassSpringDamperLinearizesToItsEquations) {
  const PluginRegistry registry = test_registry();
  const auto factory = registry.plant(kFmuDir + "/msd-me.fmu");
  const ParameterList params = factory->parameters();
  std::vector<double> values = default_values(params);
  const auto set = [&](const char* name, double v) { values[*find_parameter(params, name)] = v; };
  set("m", 2.0);
  set("k", 9.0);
  set("c", 0.6);
  const auto plant = make_plant(factory, values);
  const LinearModel lin = operating_point_linearization(*plant);
  EXPECT_NEAR(lin.A(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(lin.A(0, 1), 1.0, 1e-9);
  EXPECT_NEAR(lin.A(1, 0), -9.0 / 2.0, 1e-8);
  EXPECT_NEAR(lin.A(1, 1), -0.6 / 2.0, 1e-8);
  EXPECT_NEAR(lin.B(0), 0.0, 1e-9);
  EXPECT_NEAR(lin.B(1), 1.0 / 2.0, 1e-8);
}

TEST(FmuPlant, CoSimulationHasNoDerivativesUnlessTheCardGivesALinearization) {
  const PluginRegistry registry = test_registry();
  const auto cs = registry.plant(kFmuDir + "/msd-cs.fmu");
  const auto plant = make_plant(cs, default_values(cs->parameters()));
  EXPECT_THROW(operating_point_linearization(*plant), UsageError);

  const std::string folder = TUNER_TEST_BINARY_DIR "/cs-card";
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/card.json")
      << R"({"linearization": {"A": [[0, 1], [-4, -0.4]], "B": [0, 1]}})";
  PluginRegistry with_card = test_registry();
  with_card.set_plant_card(folder + "/card.json");
  const auto f = with_card.plant(kFmuDir + "/msd-cs.fmu");
  const LinearModel lin =
      operating_point_linearization(*make_plant(f, default_values(f->parameters())));
  EXPECT_EQ(lin.A(1, 0), -4.0);
  EXPECT_EQ(lin.B(1), 1.0);
}

TEST(FmuPlant, ConcurrentEpisodesEachHaveTheirOwnInstance) {
  const PluginRegistry registry = test_registry();
  const std::string fmu = twsb_with_card("twsb-me.fmu", TUNER_TEST_BINARY_DIR "/threads-run");
  const EpisodeRun alone = closed_loop(registry, fmu, 1e-3);
  std::vector<EpisodeRun> runs(4);
  std::vector<std::thread> threads;
  for (EpisodeRun& r : runs) threads.emplace_back([&] { r = closed_loop(registry, fmu, 1e-3); });
  for (auto& t : threads) t.join();
  for (const EpisodeRun& r : runs) EXPECT_EQ(max_difference(alone, r), 0.0);
}

TEST(FmuPlant, AFailingModelFailsItsEpisodeWithTheFmuMessage) {
  const PluginRegistry registry = test_registry();
  const auto factory = registry.plant(kFmuDir + "/msd-me.fmu");
  const ParameterList params = factory->parameters();
  std::vector<double> values = default_values(params);
  values[*find_parameter(params, "t_fail")] = 0.5;
  const auto plant = make_plant(factory, values);
  FixedFeedback controller(State{1.0, 1.0});
  Scenario scenario;
  scenario.duration = 1.0;
  scenario.initial = State(2);
  const EpisodeResult r = run_episode(*plant, controller, scenario);
  EXPECT_EQ(r.status, EpisodeStatus::failed);
  EXPECT_NEAR(r.end_time, 0.5, 1.5e-3);  // the step whose last stage reaches 0.5
  EXPECT_NE(r.message.find("fmi2GetDerivatives returned fmi2Error"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("the model failed"), std::string::npos) << r.message;
}

TEST(FmuPlant, TheUnpackedFolderIsRemovedWithTheLastUser) {
  const std::filesystem::path tmp = TUNER_TEST_BINARY_DIR "/tmpdir";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  ::setenv("TMPDIR", tmp.c_str(), 1);
  {
    const PluginRegistry registry = test_registry();
    const auto factory = registry.plant(kFmuDir + "/msd-me.fmu");
    EXPECT_FALSE(std::filesystem::is_empty(tmp));
    EXPECT_THROW(registry.plant(kFmuDir + "/msd-no-binary.fmu"), UsageError);
  }
  ::unsetenv("TMPDIR");
  EXPECT_TRUE(std::filesystem::is_empty(tmp));
}

}  // namespace
}  // namespace tuner
