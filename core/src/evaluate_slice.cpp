// The evaluation of a slice of a batch, which every backend runs: one lane group (or, without
// lanes, one episode) per oneTBB task, the longest expected first.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include "thread_annotations.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/task_order.hpp"

namespace tuner {

using detail::happens_after;
using detail::happens_before;

void evaluate_slice(const EvaluationProblem& problem, const Batch& candidates, std::size_t begin,
                    std::size_t end, std::span<EpisodeResult> out) {
  evaluate_slice(problem, candidates, begin, end, out, {});
}

void evaluate_slice(const EvaluationProblem& problem, const Batch& candidates, std::size_t begin,
                    std::size_t end, std::span<EpisodeResult> out,
                    std::span<const std::size_t> expected_steps) {
  const std::size_t cases = problem.cases.size();
  if (begin > end || end > candidates.size() || out.size() != (end - begin) * cases)
    throw std::invalid_argument("evaluate_slice: candidates [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ") of " + std::to_string(candidates.size()) +
                                " with " + std::to_string(cases) + " scenarios do not fill " +
                                std::to_string(out.size()) + " episodes");
  // One task per (lane group, scenario) pair, a group being candidates [g*W, (g+1)*W) of the
  // batch within the slice (W = lane_group_size() with lanes, 1 without), so that a candidate's
  // lane depends on its index in the batch only.
  const std::size_t width = problem.lanes && lanes_available(problem) ? lane_group_size() : 1;
  detail::SliceTasks tasks{begin, end, cases, width, begin / width, 0};
  tasks.count = begin == end ? 0 : ((end + width - 1) / width - tasks.first_group) * cases;
  // Episodes are long (~10^4 steps) and of uneven length (falls end early), and a batch is a few
  // tasks per core: each task body takes the next task of the start order (longest expected
  // first) from a shared counter, so the cores stay busy to the end whatever order oneTBB runs
  // the bodies in (grain 1, simple partitioner: one body per task).
  const std::vector<std::size_t> order = detail::task_start_order(tasks, expected_steps);
  std::atomic<std::size_t> next{0};
  happens_before(out.data());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, tasks.count, 1),
      // The slice's numbers and the span by value: a worker must not read the caller's stack
      // before happens_after (ThreadSanitizer sees no order in the uninstrumented libtbb).
      [&problem, &candidates, out, tasks, order = order.data(),
       next = &next](const tbb::blocked_range<std::size_t>& range) {
        happens_after(out.data());
        for (std::size_t body = range.begin(); body != range.end(); ++body) {
          const std::size_t task = order[next->fetch_add(1, std::memory_order_relaxed)];
          const std::size_t group = tasks.first_group + task / tasks.cases;
          const std::size_t group_begin = std::max(tasks.begin, group * tasks.width);
          const std::size_t group_end = std::min(tasks.end, (group + 1) * tasks.width);
          evaluate_lane_group(problem, candidates, group_begin, group_end, task % tasks.cases,
                              out.subspan((group_begin - tasks.begin) * tasks.cases));
        }
        happens_before(out.data());
      },
      tbb::simple_partitioner());
  happens_after(out.data());
}

}  // namespace tuner
