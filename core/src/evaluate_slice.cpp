// The evaluation of a slice of a batch, which every backend runs: one lane group (or, without
// lanes, one episode) per oneTBB task.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tuner/evaluator.hpp"

// oneTBB runs a slice's tasks after parallel_for starts them and returns after they end, but
// that ordering lives in libtbb.so, which is not built with ThreadSanitizer: under TSan, state it
// where the slice starts and ends, so that a real race in the evaluator is not lost among false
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

}  // namespace

void evaluate_slice(const EvaluationProblem& problem, const Batch& candidates, std::size_t begin,
                    std::size_t end, std::span<EpisodeResult> out) {
  const std::size_t cases = problem.cases.size();
  if (begin > end || end > candidates.size() || out.size() != (end - begin) * cases)
    throw std::invalid_argument("evaluate_slice: candidates [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ") of " + std::to_string(candidates.size()) +
                                " with " + std::to_string(cases) + " scenarios do not fill " +
                                std::to_string(out.size()) + " episodes");
  // One task per (lane group, scenario) pair, a group being candidates [g*W, (g+1)*W) of the
  // batch within the slice (W = lane_group_size() with lanes, 1 without), so that a candidate's
  // lane depends on its index in the batch only. Grain 1, simple partitioner: episodes are long
  // (~10^4 steps) and of uneven length (falls end early), so fine-grained stealing balances the
  // cores.
  const std::size_t width = problem.lanes && lanes_available(problem) ? lane_group_size() : 1;
  const std::size_t first = begin / width, last = (end + width - 1) / width;  // groups
  const std::size_t tasks = begin == end ? 0 : (last - first) * cases;
  happens_before(out.data());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, tasks, 1),
      // The slice's numbers and the span by value: a worker must not read the caller's stack
      // before happens_after (ThreadSanitizer sees no order in the uninstrumented libtbb).
      [&problem, &candidates, out, first, cases, width, begin,
       end](const tbb::blocked_range<std::size_t>& range) {
        happens_after(out.data());
        for (std::size_t task = range.begin(); task != range.end(); ++task) {
          const std::size_t group = first + task / cases;
          const std::size_t group_begin = std::max(begin, group * width);
          const std::size_t group_end = std::min(end, (group + 1) * width);
          evaluate_lane_group(problem, candidates, group_begin, group_end, task % cases,
                              out.subspan((group_begin - begin) * cases));
        }
        happens_before(out.data());
      },
      tbb::simple_partitioner());
  happens_after(out.data());
}

}  // namespace tuner
