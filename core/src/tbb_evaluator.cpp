// The oneTBB backend: the whole batch is one slice (evaluate_slice), run on this evaluator's
// task arena.
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "tuner/evaluator.hpp"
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
    set_problem(build_evaluation_problem(registry, description));
  }
  void prepare_local(EvaluationProblem problem) override { set_problem(std::move(problem)); }

  void evaluate_batch(const Batch& candidates, BatchResult& result) override {
    const EvaluationProblem& p = problem();
    result.episodes.resize(candidates.size() * p.cases.size());
    arena_.execute([&] { evaluate_slice(p, candidates, 0, candidates.size(), result.episodes); });
    combine_costs(p, result);
  }

  std::string backend() const override { return "tbb"; }
  int threads() const override { return threads_; }

 private:
  int threads_;
  std::unique_ptr<tbb::global_control> oversubscribed_;
  tbb::task_arena arena_;
};

}  // namespace

std::unique_ptr<Evaluator> make_tbb_evaluator(int threads) {
  return std::make_unique<TbbEvaluator>(threads);
}

}  // namespace tuner
