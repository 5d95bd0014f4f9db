// The oneTBB backend: the whole batch is one slice (evaluate_slice), run on this evaluator's
// task arena.
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "tuner/evaluator.hpp"
#include "tuner/problem_description.hpp"

namespace tuner {

namespace {

class TbbEvaluator final : public Evaluator {
 public:
  // No more threads than oneTBB will run (the cores this process may use): an arena asked for
  // more prints a warning of its own and runs with fewer anyway.
  explicit TbbEvaluator(int threads)
      : threads_(threads > 0 ? std::min(threads, tbb::info::default_concurrency())
                             : tbb::info::default_concurrency()),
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
  tbb::task_arena arena_;
};

}  // namespace

std::unique_ptr<Evaluator> make_tbb_evaluator(int threads) {
  return std::make_unique<TbbEvaluator>(threads);
}

}  // namespace tuner
