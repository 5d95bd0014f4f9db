// pagmo2 as a peer, on the same problem and budget as our optimizers: the step tuning of ISMC and
// MISMC, population 30, 20 generations (630 evaluations), or the generations that
// --tuner_max_evaluations=N allows (N - 30) / 30, the same seeds, the same cost targets.
// pso_gen evaluates its swarm through pagmo::thread_bfe, so it uses both cores as our evaluator
// does; sade, de1220 and cmaes have no batch evaluation in pagmo 2.18 and evaluate one candidate
// at a time.
// Each run evolves one generation per call (with memory, so the run is one continuous evolution) to
// record the best-so-far curve against the problem's evaluation counter.
#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <functional>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/batch_evaluators/thread_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "bench_support.hpp"
#include "pagmo_problem.hpp"

namespace tuner::bench {
namespace {

constexpr unsigned kPopulation = 30;
constexpr unsigned kGenerations = 20;

// One generation of each algorithm, with the adapted state kept between calls.
pagmo::algorithm make_algorithm(const std::string& name, unsigned seed) {
  if (name == "pso_gen") {
    // pagmo's defaults (Clerc-Kennedy constriction, lbest ring), velocities kept between calls.
    pagmo::pso_gen pso(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, /*memory=*/true, seed);
    pso.set_bfe(pagmo::bfe{pagmo::thread_bfe{}});
    return pagmo::algorithm{pso};
  }
  if (name == "sade") return pagmo::algorithm{pagmo::sade(1u, 2u, 1u, 1e-6, 1e-6, true, seed)};
  // de1220: pagmo's self-adaptive DE over its default set of mutation variants (jDE-style
  // adaptation of F and CR, variant_adptv 1).
  if (name == "de1220")
    return pagmo::algorithm{pagmo::de1220(1u, pagmo::de1220_statics<void>::allowed_variants, 1u,
                                          1e-6, 1e-6, /*memory=*/true, seed)};
  // cmaes: default learning rates and sigma0, bounds enforced so every candidate is in the box.
  return pagmo::algorithm{pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, /*memory=*/true,
                                       /*force_bounds=*/true, seed)};
}

void BM_Pagmo(benchmark::State& state, const std::string& algorithm_name,
              const TunedProblem& tuned) {
  if (skip_unless_built(state, tuned.controller)) return;
  const StepProblem step = make_step_problem(tuned);
  const auto shared = std::make_shared<const EvaluationProblem>(step.problem.evaluation);
  const auto steps = std::make_shared<std::atomic<std::size_t>>(0);
  const pagmo::problem problem{PagmoEpisodeProblem(shared, step.layout->box(), steps)};
  const std::size_t budget = settings().max_evaluations;
  const unsigned generations =
      settings().iterations > 0 ? static_cast<unsigned>(settings().iterations)
      : budget > 0 ? static_cast<unsigned>(iterations_for_budget(budget, kPopulation, kPopulation))
                   : kGenerations;
  // Both cores, the same as our evaluator's arena, whatever the machine has.
  tbb::task_arena arena(settings().convergence_threads);
  std::vector<Curve> curves;
  double wall_s = 0.0;
  for (auto _ : state) {
    curves.clear();
    wall_s = 0.0;
    steps->store(0);
    for (unsigned seed = 1; seed <= settings().seeds; ++seed) {
      arena.execute([&] {
        using Clock = std::chrono::steady_clock;
        const auto start = Clock::now();
        const double cpu_start = process_cpu_s();
        auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
        auto point = [&](const pagmo::population& p) {
          return CurvePoint{p.get_problem().get_fevals(), elapsed(), p.champion_f()[0],
                            process_cpu_s() - cpu_start};
        };
        // The initial population is evaluated in parallel for every algorithm.
        pagmo::population pop(problem, pagmo::bfe{pagmo::thread_bfe{}}, kPopulation, seed);
        Curve curve{point(pop)};
        pagmo::algorithm algorithm = make_algorithm(algorithm_name, seed);
        for (unsigned g = 0; g < generations; ++g) {
          pop = algorithm.evolve(pop);
          curve.push_back(point(pop));
        }
        wall_s += curve.back().wall_s;
        curves.push_back(std::move(curve));
      });
    }
  }
  state.SetLabel("pagmo " + algorithm_name + " on " + tuned.name);
  report_convergence(state, curves, cost_targets(tuned), wall_s, steps->load());
}

// The batch of BM_Batch30 (the same 30 candidates on the same cost) evaluated by pagmo's
// thread_bfe on an arena of 2 threads: against BM_Batch30/<controller>/threads:2, the wall time
// per evaluation of the two parallel evaluators, free of any difference in where optimizers search.
// The 30-candidate batch near the defaults, as our Batch and as pagmo's flat decision vectors,
// with the pagmo problem that evaluates the engine's own cost.
struct PagmoBatch {
  pagmo::problem problem;
  Batch candidates;
  pagmo::vector_double flat;
};

PagmoBatch make_pagmo_batch(const StepProblem& step) {
  const auto shared = std::make_shared<const EvaluationProblem>(step.problem.evaluation);
  PagmoBatch b{pagmo::problem{PagmoEpisodeProblem(shared, step.layout->box(),
                                                  std::make_shared<std::atomic<std::size_t>>(0))},
               swarm_near(step.default_gains, kSwarmSize),
               {}};
  for (std::size_t i = 0; i < b.candidates.size(); ++i)
    b.flat.insert(b.flat.end(), b.candidates.row(i).begin(), b.candidates.row(i).end());
  return b;
}

void BM_PagmoThreadBfe30(benchmark::State& state, const std::string& controller) {
  if (skip_unless_built(state, controller)) return;
  const int threads = static_cast<int>(state.range(0));
  const StepProblem step = make_step_problem(controller);
  const PagmoBatch batch = make_pagmo_batch(step);
  const pagmo::problem& problem = batch.problem;
  const Batch& candidates = batch.candidates;
  const pagmo::vector_double& flat = batch.flat;
  tbb::task_arena arena(threads);
  const pagmo::thread_bfe bfe;
  pagmo::vector_double costs;
  std::size_t evaluations = 0;
  for (auto _ : state) {
    arena.execute([&] { costs = bfe(problem, flat); });
    benchmark::DoNotOptimize(costs.data());
    evaluations += candidates.size();
  }
  state.counters["threads"] = threads;
  state.counters["candidates"] = static_cast<double>(candidates.size());
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
}

// Our evaluator and pagmo's thread_bfe on the same batch, both on 2 threads, back to back and
// repeated: the median of the per-pair ratios (tuner / pagmo) of wall time per batch, that is per
// evaluation, unskewed by the machine's load changing during the run.
void BM_TunerVsThreadBfe30(benchmark::State& state, const std::string& controller) {
  if (skip_unless_built(state, controller)) return;
  const int threads = settings().convergence_threads;
  const StepProblem step = make_step_problem(controller);
  const PagmoBatch batch = make_pagmo_batch(step);
  const pagmo::problem& problem = batch.problem;
  const Batch& candidates = batch.candidates;
  const pagmo::vector_double& flat = batch.flat;
  tbb::task_arena arena(threads);
  const pagmo::thread_bfe bfe;
  const std::unique_ptr<Evaluator> ours = make_tbb_evaluator(threads);
  ours->prepare_local(step.problem.evaluation);
  BatchResult result;
  pagmo::vector_double costs;
  std::vector<double> t_ours, t_pagmo;
  const OtherLoad others;
  for (auto _ : state) {
    for (std::size_t p = 0; p < settings().pairs; ++p) {
      t_ours.push_back(wall_seconds([&] { ours->evaluate_batch(candidates, result); }));
      t_pagmo.push_back(wall_seconds([&] { arena.execute([&] { costs = bfe(problem, flat); }); }));
    }
  }
  // The same cost function: the same 30 costs, or the comparison is of different work.
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (costs[i] != result.costs[i]) {
      state.SkipWithError("pagmo's costs differ from the engine's on the same candidates");
      return;
    }
  state.counters["other_processes_cores"] = others.cores();
  report_pairs(state, t_ours, t_pagmo, "tuner", "pagmo_thread_bfe", "tuner_over_pagmo");
  state.counters["threads"] = threads;
}

const bool registered = [] {
  for (const std::string c : {"ismc", "lqr"})
    run_once(benchmark::RegisterBenchmark(("BM_TunerVsThreadBfe30/" + c).c_str(),
                                          BM_TunerVsThreadBfe30, c));
  for (const std::string c : {"ismc", "lqr"})
    benchmark::RegisterBenchmark(("BM_PagmoThreadBfe30/" + c).c_str(), BM_PagmoThreadBfe30, c)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  for (const TunedProblem& p : tuned_problems())
    for (const std::string a : {"pso_gen", "sade", "de1220", "cmaes"})
      run_once(
          benchmark::RegisterBenchmark(("BM_Pagmo/" + p.name + "/" + a).c_str(), BM_Pagmo, a, p));
  return true;
}();

}  // namespace
}  // namespace tuner::bench
