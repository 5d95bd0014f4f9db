#pragma once
// What every benchmark of the suite shares: the plugins of the build tree, the problems built from
// names the way the tuner command builds them, the suite's settings, and convergence statistics.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gain_layout.hpp"
#include "problem_builder.hpp"
#include "tuner/registry.hpp"
#include "tuner/tuning.hpp"

namespace tuner::bench {

// Set once by main() from the command line, before any benchmark runs.
struct SuiteSettings {
  bool smoke = false;          // --tuner_smoke: a quick pass for CI
  std::size_t seeds = 10;      // --tuner_seeds=N: seeds per convergence benchmark
  std::size_t iterations = 0;  // --tuner_iterations=N: 0 keeps each optimizer's default (20)
  // --tuner_max_evaluations=N (or $TUNER_BENCH_MAX_EVALUATIONS): an evaluation budget per run of
  // the convergence benchmarks, which then also sets each optimizer's iterations and pagmo's
  // generations (as `tuner --max-evaluations` does) unless --tuner_iterations is given; 0 keeps
  // the paper's budgets.
  std::size_t max_evaluations = 0;
  // --tuner_threads=N: threads of the convergence runs, ours and pagmo2's (default two cores, as
  // the design asks; 1 for a long comparison on a shared machine, where CPU time then counts).
  int convergence_threads = 2;
  std::size_t pairs = 15;  // back-to-back pairs in the paired comparisons (smoke: 2)
};
SuiteSettings& settings();

// The build tree's plugins (found beside the binary), loaded once.
const PluginRegistry& registry();

// True if the registry has a controller of that name (the ISMC plugins may be missing).
bool has_controller(const std::string& name);

// Marks the benchmark skipped, with the reason, and returns true if `controller` is not built.
bool skip_unless_built(benchmark::State& state, const std::string& controller);

// A benchmark that is one whole measured run (a tuning, a set of pairs): once, wall time, in s.
benchmark::internal::Benchmark* run_once(benchmark::internal::Benchmark* b);

// The 1 m step of the paper (10 s, dt = 1 ms) with `controller` on the nominal twsb, built like
// `tuner --controller NAME`; its search box is the controller's default one. Gains are in search
// coordinates (log10 for a log-scale gain), as an optimizer sees them; the problem's controller
// maps them back: problem.evaluation is the one the description builds (what `tuner` searches),
// and an evaluator is prepared with the description.
struct StepProblem {
  app::Problem problem;
  ProblemDescription description;
  std::unique_ptr<app::GainLayout> layout;
  std::vector<double> default_gains;  // the controller's defaults (they keep the robot up)
};
StepProblem make_step_problem(const std::string& controller);

// A problem of the convergence comparison: the paper's step tuning of a controller (named after
// it), or its buildable variant (NAME_24V: the same step with `--set Vmax=24 --constraint
// max_abs_theta<=0.3 --constraint max_abs_u_commanded<=24`, the supply and tilt limits of
// docs/tuning.md part b, folded into the cost by the engine's feasibility-first ranking).
struct TunedProblem {
  std::string name;
  std::string controller;
  bool buildable = false;
};
const std::vector<TunedProblem>& tuned_problems();
StepProblem make_step_problem(const TunedProblem& tuned);

// The batch size of the batch benchmarks: the paper's MPSO population.
constexpr std::size_t kSwarmSize = 30;

// A swarm of `size` candidates within +-2 % of `gains` (a fixed pattern, the same on every call),
// all of which keep the robot up when `gains` do: every task is then a full 10 s episode, and a
// batch measurement is of the evaluator, not of when candidates happen to fall.
Batch swarm_near(const std::vector<double>& gains, std::size_t size);

// The controllers whose throughput is measured, and the pairs tuned for convergence.
const std::vector<std::string>& throughput_controllers();
const std::vector<std::string>& tuned_controllers();
const std::vector<std::string>& our_optimizers();

// An optimizer of the build tree at its defaults (population, options; iterations from the
// suite's settings if set there, else from its evaluation budget if set) over `box`, seeded with
// `seed`.
std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const Box& box,
                                          std::uint64_t seed);

// One of our optimizers in the convergence comparison: a plugin at its defaults but for the
// population (0: the plugin's) and the options given, as `tuner --optimizer O --population P
// --opt K=V` runs it; `label` names it in the benchmark's name.
struct OptimizerConfig {
  std::string label;
  std::string optimizer;
  std::size_t population = 0;
  std::vector<std::pair<std::string, double>> options;
};
const std::vector<OptimizerConfig>& convergence_optimizers();
std::unique_ptr<Optimizer> make_optimizer(const OptimizerConfig& config, const Box& box,
                                          std::uint64_t seed);

// Iterations that `budget` evaluations allow an optimizer spending `initial` evaluations and then
// `per_iteration` per iteration (at least 1), as `tuner --max-evaluations` computes them.
std::size_t iterations_for_budget(std::size_t budget, std::size_t initial,
                                  std::size_t per_iteration);

// The budget of a convergence run: settings().max_evaluations (0: none).
TuningBudget convergence_budget();

// Cost targets for the convergence benchmarks, per tuned controller (chosen from a measurement,
// see docs/benchmarks.md); none for the others. A buildable problem has its own (its costs are
// 3-6 times higher: 24 V cannot move the robot as fast).
const std::vector<double>& cost_targets(const std::string& controller);
const std::vector<double>& cost_targets(const TunedProblem& tuned);

// A run's best-so-far curve: after `evaluations` candidates, `wall_s` seconds and `cpu_s` seconds
// of the process's CPU time (all its threads), `best_cost`.
struct CurvePoint {
  std::size_t evaluations = 0;
  double wall_s = 0.0;
  double best_cost = 0.0;
  double cpu_s = 0.0;
};
using Curve = std::vector<CurvePoint>;

// The process's CPU time so far (all threads), in s: std::clock, as tune() measures its cpu_s.
double process_cpu_s();

// The first point of `curve` at or below `target`, or nullptr.
const CurvePoint* first_reaching(const Curve& curve, double target);

// Median of `values`; +infinity stands for "never", so the median is infinite when half the seeds
// or more never got there.
double median(std::vector<double> values);

// Wall time of one call of `f`, in seconds.
template <class F>
double wall_seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// How many cores other processes kept busy on average while this one measured: the machine's busy
// time (/proc/stat) minus this process's CPU time, over the wall time since construction. A
// parallel efficiency on 2 cores means something only when this is near 0.
class OtherLoad {
 public:
  OtherLoad();
  double cores() const;

 private:
  double busy_s_, own_s_, wall_s_;
};

// Publishes, for back-to-back pairs of timings (a[i] then b[i], so that a change of load on the
// machine during the run hits both halves of a pair alike): the median of a and of b in ms, the
// median of the ratios a[i] / b[i] as `ratio_name`, and the number of pairs.
void report_pairs(benchmark::State& state, const std::vector<double>& a_s,
                  const std::vector<double>& b_s, const std::string& a_name,
                  const std::string& b_name, const std::string& ratio_name);

// Publishes, for curves of several seeds on one problem: median, best and worst final cost and each
// seed's (final_cost@seed<k>), median evaluations, wall and CPU time to each target (-1 when the
// median seed does not reach it), how many seeds reached each target, total evaluations, wall and
// CPU time per evaluation, wall time per integration step (`total_steps` over all the runs'
// episodes).
void report_convergence(benchmark::State& state, const std::vector<Curve>& curves,
                        const std::vector<double>& targets, double total_wall_s,
                        std::size_t total_steps);

}  // namespace tuner::bench
