// The per-step cost of an episode, piece by piece, to see where the time of the ISMC episode goes
// and what speed work could gain: the plant's derivative, the RK4 step (twsb's own, with the
// derivative inlined), the affine model (twsb's analytic one, computed by the model-based
// controllers every step) and each controller's update. Single calls on one thread at a state of
// a typical episode, through the loaded plugins as the engine calls them. The `_latency` variants
// chain each call on the one before (the next call's state depends on the last result), as an
// episode does: an episode's step costs at least the RK4 step's latency plus the update's, which
// the calls on one state, overlapped by the CPU, do not show.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::bench {
namespace {

const State kTypical{0.3, 0.4, 0.05, -0.2};  // x, x_dot, theta, theta_dot mid-step

void BM_PlantCall(benchmark::State& state, const std::string& what) {
  const StepProblem step = make_step_problem("state-feedback");
  const Plant& plant = *step.problem.evaluation.cases.front().plant;
  State s = kTypical;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    if (what == "derivative") {
      State d = plant.derivative(s, {1.0, 0.0});
      benchmark::DoNotOptimize(d);
    } else if (what == "rk4_step") {
      State next = plant.step(s, {1.0, 0.0}, 1e-3);
      benchmark::DoNotOptimize(next);
    } else {
      AffineModel m = plant.affine(s, 0.0);
      benchmark::DoNotOptimize(m);
    }
  }
  state.SetLabel("twsb");
}

// 100 RK4 steps in a row from kTypical (0.1 s, the robot leaning, within pi/4), each from the
// last one's result (Time is per 100 steps; steps/s).
void BM_StepLatency(benchmark::State& state) {
  constexpr int kSteps = 100;
  const StepProblem step = make_step_problem("state-feedback");
  const Plant& plant = *step.problem.evaluation.cases.front().plant;
  for (auto _ : state) {
    State s = kTypical;
    for (int i = 0; i < kSteps; ++i) s = plant.step(s, {1.0, 0.0}, 1e-3);
    benchmark::DoNotOptimize(s);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kSteps,
                                                 benchmark::Counter::kIsRate);
  state.SetLabel("twsb");
}

void BM_ControllerUpdate(benchmark::State& state, const std::string& controller, bool chained) {
  if (skip_unless_built(state, controller)) return;
  const StepProblem step = make_step_problem(controller);
  const EvaluationProblem& problem = step.problem.evaluation;
  const ScenarioCase& c = problem.cases.front();
  const ControllerSetup setup{problem.model.get(), c.scenario.dt, &problem.model->shape()};
  const std::unique_ptr<Controller> ctl = problem.controller->create(step.default_gains, setup);
  const Reference ref = c.scenario.reference.at(0.0);
  State s = kTypical;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    double u = ctl->update(static_cast<double>(k++) * c.scenario.dt, s, ref);
    benchmark::DoNotOptimize(u);
    // The next state depends on u (by less than an ulp of it: the state stays kTypical).
    if (chained) s[3] = kTypical[3] + u * 1e-300;
  }
}

const bool registered = [] {
  for (const std::string w : {"derivative", "rk4_step", "affine"})
    benchmark::RegisterBenchmark(("BM_StepCost/plant/" + w).c_str(), BM_PlantCall, w);
  benchmark::RegisterBenchmark("BM_StepCost/plant/rk4_step_latency", BM_StepLatency);
  for (const std::string& c : throughput_controllers()) {
    benchmark::RegisterBenchmark(("BM_StepCost/update/" + c).c_str(), BM_ControllerUpdate, c,
                                 false);
    benchmark::RegisterBenchmark(("BM_StepCost/update_latency/" + c).c_str(), BM_ControllerUpdate,
                                 c, true);
  }
  return true;
}();

}  // namespace
}  // namespace tuner::bench
