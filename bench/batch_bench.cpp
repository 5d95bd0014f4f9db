// Batch evaluation: a swarm of 30 candidates (the paper's MPSO population) evaluated by the oneTBB
// evaluator at 1 and 2 threads. Wall time is what the user waits for, so UseRealTime; speedup and
// parallel efficiency are computed from the two wall times of one run by bench/summarize.py. The
// candidates (bench_support.hpp) all keep the robot up, so the tasks are of equal length.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::bench {
namespace {

void BM_Batch(benchmark::State& state, const std::string& controller) {
  if (skip_unless_built(state, controller)) return;
  const int threads = static_cast<int>(state.range(0));
  const StepProblem step = make_step_problem(controller);
  const EvaluationProblem& problem = step.problem.evaluation;
  const Batch candidates = swarm_near(step.default_gains, kSwarmSize);
  const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(threads);
  evaluator->prepare_local(problem);
  BatchResult result;
  std::size_t steps = 0, episodes = 0;
  for (auto _ : state) {
    evaluator->evaluate_batch(candidates, result);
    benchmark::DoNotOptimize(result.costs.data());
    steps += result.steps;
    episodes += result.episodes.size();
  }
  for (const EpisodeResult& e : result.episodes)
    if (e.status != EpisodeStatus::completed) {
      state.SkipWithError("a candidate of the batch fell: the batch would not be uniform");
      return;
    }
  state.counters["threads"] = threads;
  state.counters["candidates"] = static_cast<double>(kSwarmSize);
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(episodes), benchmark::Counter::kIsRate);
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// The speedup from one run that the machine's load cannot skew: the same batch on 1 thread, then
// at once on 2, repeated; the median of the per-pair ratios t1 / t2 is the speedup, half of it the
// parallel efficiency on 2 cores.
void BM_Batch30Speedup(benchmark::State& state, const std::string& controller) {
  if (skip_unless_built(state, controller)) return;
  const StepProblem step = make_step_problem(controller);
  const EvaluationProblem& problem = step.problem.evaluation;
  const Batch candidates = swarm_near(step.default_gains, kSwarmSize);
  const std::unique_ptr<Evaluator> one = make_tbb_evaluator(1);
  const std::unique_ptr<Evaluator> two = make_tbb_evaluator(2);
  one->prepare_local(problem);
  two->prepare_local(problem);
  BatchResult result;
  std::vector<double> t1, t2;
  const OtherLoad others;
  for (auto _ : state) {
    for (std::size_t p = 0; p < settings().pairs; ++p) {
      t1.push_back(wall_seconds([&] { one->evaluate_batch(candidates, result); }));
      t2.push_back(wall_seconds([&] { two->evaluate_batch(candidates, result); }));
    }
  }
  state.counters["other_processes_cores"] = others.cores();
  report_pairs(state, t1, t2, "threads_1", "threads_2", "speedup");
  state.counters["efficiency"] = state.counters["speedup"] / 2.0;
}

const bool registered = [] {
  for (const std::string& c : {std::string("ismc"), std::string("lqr")})
    run_once(
        benchmark::RegisterBenchmark(("BM_Batch30Speedup/" + c).c_str(), BM_Batch30Speedup, c));
  for (const std::string& c : {std::string("ismc"), std::string("lqr")})
    benchmark::RegisterBenchmark(("BM_Batch30/" + c).c_str(), BM_Batch, c)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace tuner::bench
