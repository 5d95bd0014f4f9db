// The oneTBB backend: every (candidate, scenario) pair is one task on a task arena.
#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <span>

#include "tuner/evaluator.hpp"

// oneTBB runs a batch's tasks after parallel_for starts them and returns after they end, but
// that ordering lives in libtbb.so, which is not built with ThreadSanitizer: under TSan, state it
// where the batch starts and ends, so that a real race in the evaluator is not lost among false
// ones (tools/ci/tsan.supp covers the task objects inside TBB's headers). No cost otherwise.
#if defined(__SANITIZE_THREAD__)
#define TUNER_ANNOTATE_THREADS 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TUNER_ANNOTATE_THREADS 1
#endif
#endif
#ifdef TUNER_ANNOTATE_THREADS
#include <sanitizer/tsan_interface.h>
#endif

namespace tuner {

namespace {

// Everything one thread did before happens_before(p) is visible to another after
// happens_after(p).
inline void happens_before([[maybe_unused]] const void* p) {
#ifdef TUNER_ANNOTATE_THREADS
  __tsan_release(const_cast<void*>(p));
#endif
}
inline void happens_after([[maybe_unused]] const void* p) {
#ifdef TUNER_ANNOTATE_THREADS
  __tsan_acquire(const_cast<void*>(p));
#endif
}

class TbbEvaluator final : public Evaluator {
 public:
  // No more threads than oneTBB will run (the cores this process may use): an arena asked for
  // more prints a warning of its own and runs with fewer anyway.
  explicit TbbEvaluator(int threads)
      : threads_(threads > 0 ? std::min(threads, tbb::info::default_concurrency())
                             : tbb::info::default_concurrency()),
        arena_(threads_) {}

  void evaluate_batch(const EvaluationProblem& problem, const Batch& candidates,
                      BatchResult& result) override {
    const std::size_t cases = problem.cases.size();
    result.episodes.resize(candidates.size() * cases);
    // One task per (lane group, scenario) pair; a group is one candidate without lanes. Grain 1,
    // simple partitioner: episodes are long (~10^4 steps) and of uneven length (falls end early),
    // so fine-grained stealing balances the cores.
    const std::size_t group = problem.lanes && lanes_available(problem) ? lane_group_size() : 1;
    const std::size_t groups = (candidates.size() + group - 1) / group;
    const std::size_t tasks = groups * cases;
    const std::span<EpisodeResult> episodes(result.episodes);
    happens_before(&result);
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, tasks, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            happens_after(&result);
            for (std::size_t task = range.begin(); task != range.end(); ++task) {
              const std::size_t begin = task / cases * group;
              const std::size_t end = std::min(begin + group, candidates.size());
              evaluate_lane_group(problem, candidates, begin, end, task % cases,
                                  episodes.subspan(begin * cases));
            }
            happens_before(&result);
          },
          tbb::simple_partitioner());
    });
    happens_after(&result);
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
