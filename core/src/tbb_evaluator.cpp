// The oneTBB backend: the whole batch is one slice (evaluate_slice), run on this evaluator's
// task arena, its longest episodes started first as forecast from the candidates evaluated
// before (lane_grouping.hpp).
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

#include "tuner/evaluator.hpp"
#include "tuner/lane_grouping.hpp"
#include "tuner/problem_description.hpp"

namespace tuner {

namespace {

// The threads an evaluator asked for `threads` (0: all cores) runs: no more than oneTBB will run
// (the cores this process may use; an arena asked for more prints a warning of its own and runs
// with fewer anyway). Under the test hook TUNER_TEST_OVERSUBSCRIBE (any value) as many as asked,
// so the thread tests run 4 threads on a 2-core machine (docs/reliability.md). Never set it
// outside a test.
int threads_to_run(int threads) {
  const int cores = tbb::info::default_concurrency();
  if (threads <= 0) return cores;
  return std::getenv("TUNER_TEST_OVERSUBSCRIBE") != nullptr ? threads : std::min(threads, cores);
}

class TbbEvaluator final : public Evaluator {
 public:
  explicit TbbEvaluator(int threads)
      : threads_(threads_to_run(threads)),
        // More threads than cores (the test hook only): oneTBB's worker pool must grow to them.
        oversubscribed_(threads_ > tbb::info::default_concurrency()
                            ? std::make_unique<tbb::global_control>(
                                  tbb::global_control::max_allowed_parallelism, threads_)
                            : nullptr),
        arena_(threads_) {}

  void prepare(const PluginRegistry& registry, const ProblemDescription& description) override {
    start_workers();
    set_problem(build_evaluation_problem(registry, description));
    grouping_.reset();
  }
  void prepare_local(EvaluationProblem problem) override {
    start_workers();
    set_problem(std::move(problem));
    grouping_.reset();
  }

  void evaluate_batch(const Batch& candidates, BatchResult& result) override {
    const EvaluationProblem& p = problem();
    const Batch& arranged = grouping_.arrange(p, candidates);
    result.episodes.resize(candidates.size() * p.cases.size());
    arena_.execute([&] {
      result.lane_steps = evaluate_slice(p, arranged, 0, arranged.size(), result.episodes,
                                         grouping_.expected_steps());
    });
    grouping_.finish(p, result);
    combine_costs(p, result);
  }

  void run_jobs(std::span<const std::function<void()>> jobs) override {
    arena_.execute([&] { run_jobs_in_parallel(jobs); });
  }

  LaneForecast lane_forecast() const override { return grouping_.forecast(); }
  void set_lane_forecast(LaneForecast forecast) override {
    grouping_.set_forecast(std::move(forecast));
  }

  std::string backend() const override { return "tbb"; }
  int threads() const override { return threads_; }

 private:
  // oneTBB starts an arena's worker threads at its first parallel work: a task with nothing to
  // do, queued now, has them start while the problem is built, not in the first batch.
  void start_workers() {
    if (threads_ > 1 && !workers_started_) arena_.enqueue([] {});
    workers_started_ = true;
  }

  int threads_;
  std::unique_ptr<tbb::global_control> oversubscribed_;
  tbb::task_arena arena_;
  bool workers_started_ = false;
  detail::LaneGrouping grouping_;  // the lane groups by forecast, longest first
};

}  // namespace

std::unique_ptr<Evaluator> make_tbb_evaluator(int threads) {
  return std::make_unique<TbbEvaluator>(threads);
}

}  // namespace tuner
