// Optimizer overhead: the time an optimizer spends in ask() + tell() per iteration, against the
// time the engine spends evaluating that iteration's candidates, in a real tuning run (ISMC on the
// step, 2 threads, the optimizer's default population and iterations). The optimizer and the
// evaluator are wrapped by timers, so both are measured inside the same tune() call.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench_support.hpp"

namespace tuner::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

class TimedOptimizer final : public Optimizer {
 public:
  explicit TimedOptimizer(Optimizer& inner) : inner_(inner) {}
  const Batch& ask() override {
    const auto start = Clock::now();
    const Batch& batch = inner_.ask();
    seconds_ += seconds_since(start);
    return batch;
  }
  void tell(std::span<const double> costs) override {
    const auto start = Clock::now();
    inner_.tell(costs);
    seconds_ += seconds_since(start);
  }
  std::size_t iteration() const override { return inner_.iteration(); }
  std::size_t total_iterations() const override { return inner_.total_iterations(); }
  double seconds() const { return seconds_; }

 private:
  Optimizer& inner_;
  double seconds_ = 0.0;
};

class TimedEvaluator final : public Evaluator {
 public:
  explicit TimedEvaluator(Evaluator& inner) : inner_(inner) {}
  void prepare(const PluginRegistry& registry, const ProblemDescription& description) override {
    inner_.prepare(registry, description);
    set_problem(inner_.problem());
  }
  void prepare_local(EvaluationProblem problem) override {
    inner_.prepare_local(problem);
    set_problem(std::move(problem));
  }
  void evaluate_batch(const Batch& candidates, BatchResult& result) override {
    const auto start = Clock::now();
    inner_.evaluate_batch(candidates, result);
    seconds_ += seconds_since(start);
  }
  std::string backend() const override { return inner_.backend(); }
  int threads() const override { return inner_.threads(); }
  double seconds() const { return seconds_; }

 private:
  Evaluator& inner_;
  double seconds_ = 0.0;
};

void BM_OptimizerOverhead(benchmark::State& state, const std::string& optimizer_name) {
  const std::string controller = has_controller("ismc") ? "ismc" : "lqr";
  const StepProblem step = make_step_problem(controller);
  const std::unique_ptr<Evaluator> tbb = make_tbb_evaluator(settings().convergence_threads);
  double optimizer_s = 0.0, evaluation_s = 0.0, wall_s = 0.0;
  std::size_t iterations = 0, evaluations = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const std::unique_ptr<Optimizer> inner =
        make_optimizer(optimizer_name, step.layout->box(), seed++);
    TimedOptimizer optimizer(*inner);
    TimedEvaluator evaluator(*tbb);
    evaluator.prepare_local(step.problem.evaluation);
    const TuningResult r = tune(optimizer, {optimizer_name, step.layout->box(), {}}, evaluator, {});
    optimizer_s += optimizer.seconds();
    evaluation_s += evaluator.seconds();
    wall_s += r.wall_s;
    iterations += optimizer.total_iterations();
    evaluations += r.evaluations;
  }
  state.SetLabel(controller);
  state.counters["ask_tell_us_per_iteration"] = 1e6 * optimizer_s / iterations;
  state.counters["evaluate_ms_per_iteration"] = 1e3 * evaluation_s / iterations;
  state.counters["overhead_percent"] = 100.0 * optimizer_s / evaluation_s;
  // What tune() itself spends besides the two (bookkeeping, history), for completeness.
  state.counters["loop_percent"] = 100.0 * (wall_s - optimizer_s - evaluation_s) / evaluation_s;
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

const bool registered = [] {
  for (const std::string& o : our_optimizers())
    run_once(benchmark::RegisterBenchmark(("BM_OptimizerOverhead/" + o).c_str(),
                                          BM_OptimizerOverhead, o));
  return true;
}();

}  // namespace
}  // namespace tuner::bench
