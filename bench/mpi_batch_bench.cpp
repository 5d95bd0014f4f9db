// Per-batch cost of the MPI evaluator against the oneTBB one on this machine: the same batch of
// 30 candidates (the 1 m step of the paper with ISMC), 2 ranks x 1 thread against 1 rank x 2
// threads. Run under mpirun with 2 ranks (docs/distributed.md):
//   mpirun --bind-to none -np 2 build/bin/tuner_mpi_bench --benchmark_repetitions=5 \
//       --benchmark_enable_random_interleaving=true
// Rank 0 runs the benchmarks; the other ranks build the same problem and serve. Counters:
// batches/s (their ratio is the MPI/TBB throughput), bytes sent and received per batch, slices
// per batch.
#include <benchmark/benchmark.h>

#include <iostream>

#include "bench_support.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/mpi/mpi_evaluator.hpp"

namespace tuner::bench {
namespace {

const std::string kController = "ismc";
mpi::WorkQueue* g_queue = nullptr;

// The step problem, or (range 1) its episodes cut to 10 steps: a batch that costs almost nothing
// to simulate, so its time is the evaluator's own per-batch cost. Every rank builds both alike.
const StepProblem& step_problem(bool short_episodes) {
  static const StepProblem full = make_step_problem(kController);
  static const StepProblem cut = [] {
    StepProblem p = make_step_problem(kController);
    for (ScenarioCase& c : p.problem.evaluation.cases) c.scenario.duration = 10 * c.scenario.dt;
    return p;
  }();
  return short_episodes ? cut : full;
}

void report(benchmark::State& state, const BatchResult& result, std::size_t batches) {
  for (const EpisodeResult& e : result.episodes)
    if (e.status != EpisodeStatus::completed) {
      state.SkipWithError("a candidate of the batch fell: the batch would not be uniform");
      return;
    }
  state.counters["candidates"] = static_cast<double>(kSwarmSize);
  state.counters["batches/s"] =
      benchmark::Counter(static_cast<double>(batches), benchmark::Counter::kIsRate);
}

void BM_TbbBatch(benchmark::State& state) {
  const StepProblem& step = step_problem(state.range(0) != 0);
  const Batch candidates = swarm_near(step.default_gains, kSwarmSize);
  const std::unique_ptr<Evaluator> evaluator = make_tbb_evaluator(2);
  evaluator->prepare_local(step.problem.evaluation);
  BatchResult result;
  std::size_t batches = 0;
  for (auto _ : state) {
    evaluator->evaluate_batch(candidates, result);
    benchmark::DoNotOptimize(result.costs.data());
    ++batches;
  }
  state.counters["ranks"] = 1;
  state.counters["threads"] = evaluator->threads();
  report(state, result, batches);
}

void BM_MpiBatch(benchmark::State& state) {
  const StepProblem& step = step_problem(state.range(0) != 0);
  const Batch candidates = swarm_near(step.default_gains, kSwarmSize);
  mpi::MpiEvaluator evaluator(*g_queue, 1);
  evaluator.prepare_with(step.problem.evaluation, mpi::Bytes(1, state.range(0) != 0 ? 1 : 0));
  BatchResult result;
  std::size_t batches = 0;
  for (auto _ : state) {
    evaluator.evaluate_batch(candidates, result);
    benchmark::DoNotOptimize(result.costs.data());
    ++batches;
  }
  state.counters["ranks"] = evaluator.info().ranks;
  state.counters["threads"] = 1;
  state.counters["bytes_sent/batch"] = static_cast<double>(evaluator.info().last_batch_bytes_sent);
  state.counters["bytes_received/batch"] =
      static_cast<double>(evaluator.info().last_batch_bytes_received);
  // What the scaling model (bench/mpi_model.py) divides the per-batch overhead by.
  const std::size_t slice = mpi::slice_size(kSwarmSize, 2);
  state.counters["slices/batch"] = static_cast<double>((kSwarmSize + slice - 1) / slice);
  state.counters["lane_group"] = static_cast<double>(lane_group_size());
  report(state, result, batches);
}

// Argument: 0 the paper's 10 s episodes, 1 episodes of 10 steps (the per-batch overhead).
// No MinTime of their own: --benchmark_min_time sets it (docs/distributed.md runs many short,
// interleaved repetitions, so TBB and MPI meet the same load of a shared host).
BENCHMARK(BM_TbbBatch)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_MpiBatch)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace tuner::bench

int main(int argc, char** argv) {
  using namespace tuner;
  mpi::Session& session = mpi::Session::get();
  if (session.rank() != 0) {
    // One MpiEvaluator per benchmark: its setup byte says which problem its batches use.
    mpi::serve_evaluations(
        session, [](std::span<const char> setup, const EvaluationProblem*& problem) {
          problem = &bench::step_problem(!setup.empty() && setup[0] == 1).problem.evaluation;
          return 1;  // 2 ranks x 1 thread
        });
    return 0;
  }
  if (session.size() != 2) {
    std::cerr << "tuner_mpi_bench: run it under mpirun -np 2 (2 ranks x 1 thread)\n";
    return 2;
  }
  mpi::WorkQueue queue(session, {.timeout_s = 600.0, .root_evaluates = true, .in_flight = 2});
  bench::g_queue = &queue;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
