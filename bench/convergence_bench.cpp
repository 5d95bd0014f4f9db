// Convergence speed on 2 cores: each of our optimizers tuning ISMC and MISMC on the 1 m step at its
// paper settings (mpso, pso: 30 x 20; mcs, cs: 25 x 20) or its defaults (cmaes 10 x 100, de
// 30 x 33, random 25 x 40), over several seeds; or, with --tuner_max_evaluations=N, each at its
// default population with the iterations and the evaluation budget N allows. Reports the median
// evaluations and wall time to reach each cost target (bench_support.cpp) and the final costs.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench_support.hpp"

namespace tuner::bench {
namespace {

void BM_Convergence(benchmark::State& state, const OptimizerConfig& config,
                    const TunedProblem& tuned) {
  if (skip_unless_built(state, tuned.controller)) return;
  const StepProblem step = make_step_problem(tuned);
  const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(settings().convergence_threads);
  evaluator->prepare(registry(), step.description);
  std::vector<Curve> curves;
  double wall_s = 0.0;
  std::size_t steps = 0;
  for (auto _ : state) {
    curves.clear();
    wall_s = 0.0;
    steps = 0;
    for (std::uint64_t seed = 1; seed <= settings().seeds; ++seed) {
      const std::unique_ptr<Optimizer> optimizer = make_optimizer(config, step.layout->box(), seed);
      // The curve from the history as each iteration ends, with the run's CPU time then.
      Curve curve;
      TuningCallbacks record;
      record.on_iteration = [&curve](const HistoryEntry& h, const TuningResult& so_far) {
        curve.push_back({h.evaluations, h.wall_s, h.best_cost, so_far.cpu_s});
      };
      const TuningResult r = tune(*optimizer, {config.optimizer, step.layout->box(), {}},
                                  *evaluator, convergence_budget(), record);
      curves.push_back(std::move(curve));
      wall_s += r.wall_s;
      steps += r.steps;
    }
  }
  state.SetLabel(config.label + " on " + tuned.name);
  report_convergence(state, curves, cost_targets(tuned), wall_s, steps);
}

const bool registered = [] {
  for (const TunedProblem& p : tuned_problems())
    for (const OptimizerConfig& o : convergence_optimizers())
      run_once(benchmark::RegisterBenchmark(("BM_Convergence/" + p.name + "/" + o.label).c_str(),
                                            BM_Convergence, o, p));
  return true;
}();

}  // namespace
}  // namespace tuner::bench
