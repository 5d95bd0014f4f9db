// The lane path against the scalar one: one lane group (kLaneWidth candidates near the
// controller's defaults, all of which stay up) on the paper's 1 m step, on the calling thread.
// BM_Lanes/<controller> runs evaluate_lane_group with lanes on, BM_LanesScalar/<controller> the
// same group with lanes off; both publish ns per candidate-step, which bench/summarize.py divides
// into BM_ReferenceLoop/ismc's ns per step (the plain scalar loop) in the same run.
#include <benchmark/benchmark.h>

#include <span>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "bench_support.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/lanes.hpp"

namespace tuner::bench {
namespace {

void BM_LaneGroup(benchmark::State& state, const std::string& controller, bool lanes) {
  if (skip_unless_built(state, controller)) return;
  StepProblem step = make_step_problem(controller);
  EvaluationProblem& problem = step.problem.evaluation;
  problem.lanes = lanes;
  if (lanes && !lanes_available(problem)) {
    state.SkipWithError((controller + " on twsb offers no lanes").c_str());
    return;
  }
  const Batch group = swarm_near(step.default_gains, kLaneWidth);
  std::vector<EpisodeResult> episodes(kLaneWidth);
  std::size_t steps = 0, fallen = 0;
  const std::size_t allocations_before = allocation_count();
  for (auto _ : state) {
    evaluate_lane_group(problem, group, 0, kLaneWidth, 0, episodes);
    benchmark::DoNotOptimize(episodes.data());
    for (const EpisodeResult& e : episodes) {
      steps += e.steps;
      fallen += e.status != EpisodeStatus::completed;
    }
  }
  const std::size_t allocations = allocation_count() - allocations_before;
  if (fallen > 0) state.SkipWithError("a candidate of the group does not stay up on the step");
  state.counters["candidate_steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["ns_per_candidate_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["allocations_per_group"] =
      static_cast<double>(allocations) / static_cast<double>(state.iterations());
}

const bool registered = [] {
  for (const std::string c : {"ismc", "mismc", "lqr", "state-feedback"}) {
    benchmark::RegisterBenchmark(("BM_Lanes/" + c).c_str(), BM_LaneGroup, c, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_LanesScalar/" + c).c_str(), BM_LaneGroup, c, false)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace tuner::bench
