// The twsb FMU (tests/fmu/models/twsb.c, built by the tests) against the native twsb plant: one
// 10 s episode of the 1 m step, dt = 1 ms, under the same LQR state feedback on one thread, as
// the native plant, the Model Exchange FMU (the engine's RK4 over fmi2GetDerivatives, four
// fmi2SetTime/SetContinuousStates/GetDerivatives per step plus the step's completion) and the
// Co-Simulation FMU (one fmi2DoStep per step). What an FMU costs per episode beyond the model.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bench_support.hpp"
#include "tuner/episode.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/scenario.hpp"

namespace tuner::bench {
namespace {

// The FMU copied beside its card into a folder of the benchmark's own.
std::string fmu_with_card(const std::string& name) {
  const std::filesystem::path from = std::filesystem::path(TUNER_BENCH_FMU_DIR) / name;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tuner-fmu-bench";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(from, dir / name, std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / (name + ".json"))
      << R"({"input": "Va", "tracked": "x", "terminal_windows": [{"state": "theta", )"
         R"("lower": -0.5, "upper": 0.5, "verb": "fell"}]})";
  return (dir / name).string();
}

void BM_FmuEpisode(benchmark::State& state, const std::string& which) {
  const std::string name = which == "native" ? "twsb" : fmu_with_card("twsb-" + which + ".fmu");
  if (which != "native" && !std::filesystem::exists(std::filesystem::path(TUNER_BENCH_FMU_DIR) /
                                                    ("twsb-" + which + ".fmu"))) {
    state.SkipWithError("the test FMUs are not built (cmake --build build --target test_fmus)");
    return;
  }
  const auto factory = registry().plant(name);  // unpacked: the copy is no longer needed
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / "tuner-fmu-bench");
  const auto plant = make_plant(factory, default_values(factory->parameters()));
  const auto twsb = registry().plant("twsb");
  const auto native = make_plant(twsb, default_values(twsb->parameters()));
  const LinearModel lin = operating_point_linearization(*native);
  const StateFeedbackLaw law = make_state_feedback_law(
      native->shape(), lin, diagonal_lqr_gain(lin, State{100, 10, 1, 1}, 0.1));
  Scenario scenario = named_scenario("step", plant->shape());
  fit_to_plant(scenario, plant->shape(), "bench");
  scenario.terminal_limit = 0.5;
  double ise = 0.0;
  std::size_t episodes = 0;
  for (auto _ : state) {
    StateFeedbackController controller(law);
    const EpisodeResult r = run_episode(*plant, controller, scenario);
    if (r.status != EpisodeStatus::completed) {
      state.SkipWithError(("the episode did not complete: " + r.message).c_str());
      return;
    }
    ise = r.metrics.ise;
    ++episodes;
  }
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(episodes), benchmark::Counter::kIsRate);
  state.counters["ise"] = ise;
}

BENCHMARK_CAPTURE(BM_FmuEpisode, native, std::string("native"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FmuEpisode, me, std::string("me"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FmuEpisode, cs, std::string("cs"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tuner::bench
