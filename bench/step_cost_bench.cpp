// The per-step cost of an episode, piece by piece, to see where the time of the ISMC episode goes
// and what speed work could gain: the plant's derivative, the RK4 step (twsb's own, with the
// derivative inlined), the affine model (twsb's analytic one, computed by the model-based
// controllers every step) and each controller's update. Single calls on one thread at a state of
// a typical episode, through the loaded plugins as the engine calls them.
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

void BM_ControllerUpdate(benchmark::State& state, const std::string& controller) {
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
  }
}

const bool registered = [] {
  for (const std::string w : {"derivative", "rk4_step", "affine"})
    benchmark::RegisterBenchmark(("BM_StepCost/plant/" + w).c_str(), BM_PlantCall, w);
  for (const std::string& c : throughput_controllers())
    benchmark::RegisterBenchmark(("BM_StepCost/update/" + c).c_str(), BM_ControllerUpdate, c);
  return true;
}();

}  // namespace
}  // namespace tuner::bench
