// The oneTBB backend: every (candidate, scenario) pair is one task on a task arena.
#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "tuner/evaluator.hpp"

namespace tuner {

namespace {

class TbbEvaluator final : public Evaluator {
 public:
  explicit TbbEvaluator(int threads)
      : threads_(threads > 0 ? threads : tbb::info::default_concurrency()), arena_(threads_) {}

  void evaluate_batch(const EvaluationProblem& problem, const Batch& candidates,
                      BatchResult& result) override {
    const std::size_t cases = problem.cases.size();
    const std::size_t tasks = candidates.size() * cases;
    result.episodes.resize(tasks);
    // One episode per task (grain 1, simple partitioner): episodes are long (~10^4 steps) and
    // of uneven length (falls end early), so fine-grained stealing balances the cores.
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, tasks, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t task = range.begin(); task != range.end(); ++task) {
              const std::size_t candidate = task / cases;
              const std::size_t scenario = task % cases;
              result.episodes[task] =
                  evaluate_episode(problem, candidates.row(candidate), problem.cases[scenario]);
            }
          },
          tbb::simple_partitioner());
    });
    combine_costs(problem, result);
  }

  std::string backend() const override { return "tbb"; }
  int threads() const override { return threads_; }

 private:
  int threads_;
  tbb::task_arena arena_;
};

}  // namespace

std::unique_ptr<Evaluator> make_tbb_evaluator(int threads) {
  return std::make_unique<TbbEvaluator>(threads);
}

}  // namespace tuner
