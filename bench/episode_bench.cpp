// Episode throughput: one 10 s step episode (dt = 1 ms, 10,000 RK4 steps) of each controller with
// its default gains on the nominal twsb, on one thread, through the engine's evaluate_episode.
#include <benchmark/benchmark.h>

#include <string>

#include "allocation_counter.hpp"
#include "bench_support.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::bench {
namespace {

void BM_Episode(benchmark::State& state, const std::string& controller) {
  if (skip_unless_built(state, controller)) return;
  const StepProblem step = make_step_problem(controller);
  const EvaluationProblem& problem = step.problem.evaluation;
  const ScenarioCase& step_case = problem.cases.front();
  // Heap allocations per step: the allocations of this episode beyond those of the same episode
  // cut to a tenth of its length, per extra step. Whatever an episode allocates once (creating
  // the controller) cancels; only what the step loop allocates is left.
  ScenarioCase short_case = step_case;
  short_case.scenario.duration = step_case.scenario.duration / 10.0;
  const std::size_t before_short = allocation_count();
  const EpisodeResult short_run = evaluate_episode(problem, step.default_gains, short_case);
  const std::size_t before_full = allocation_count();
  const EpisodeResult full_run = evaluate_episode(problem, step.default_gains, step_case);
  const double loop_allocations = static_cast<double>(allocation_count() - before_full) -
                                  static_cast<double>(before_full - before_short);
  const double allocations_per_step =
      loop_allocations / static_cast<double>(full_run.steps - short_run.steps);

  std::size_t steps = 0, episodes = 0, fallen = 0;
  double ise = 0.0;
  const std::size_t allocations_before = allocation_count();
  for (auto _ : state) {
    const EpisodeResult r = evaluate_episode(problem, step.default_gains, step_case);
    benchmark::DoNotOptimize(r.metrics);
    steps += r.steps;
    ++episodes;
    if (r.status != EpisodeStatus::completed) ++fallen;
    ise = r.metrics.ise;
  }
  const std::size_t allocations = allocation_count() - allocations_before;
  // A benchmark of an episode that falls would time a shorter run: refuse it.
  if (fallen > 0) state.SkipWithError("the default gains do not keep the robot up on the step");
  // The step loop allocates nothing (issue 15's target): a benchmark that finds otherwise fails,
  // and with it bench_smoke.
  if (allocations_per_step != 0.0)
    state.SkipWithError(("the step loop allocates: " + std::to_string(allocations_per_step) +
                         " heap allocations per step")
                            .c_str());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(episodes), benchmark::Counter::kIsRate);
  state.counters["steps_per_episode"] = episodes ? static_cast<double>(steps) / episodes : 0.0;
  state.counters["ise"] = ise;
  // Per episode, whatever its 10,000 steps: creating the controller, nothing in the step loop.
  state.counters["allocations_per_episode"] =
      episodes ? static_cast<double>(allocations) / episodes : 0.0;
  state.counters["allocations_per_step"] = allocations_per_step;
}

const bool registered = [] {
  for (const std::string& c : throughput_controllers())
    benchmark::RegisterBenchmark(("BM_Episode/" + c).c_str(), BM_Episode, c)
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace tuner::bench
