// The evaluation of a slice of a batch, which every backend runs: with lanes, one lane runner per
// thread on shared per-scenario queues; without, one episode per oneTBB task; the longest
// expected first either way.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "lane_queue.hpp"
#include "thread_annotations.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/lanes.hpp"
#include "tuner/task_order.hpp"

namespace tuner {

using detail::happens_after;
using detail::happens_before;

std::size_t evaluate_slice(const EvaluationProblem& problem, const Batch& candidates,
                           std::size_t begin, std::size_t end, std::span<EpisodeResult> out) {
  return evaluate_slice(problem, candidates, begin, end, out, {});
}

namespace {

// Without lanes: one task per (candidate, scenario) pair. Episodes are long (~10^4 steps) and of
// uneven length (falls end early), and a batch is a few tasks per core: each task body takes the
// next task of the start order (longest expected first) from a shared counter, so the cores stay
// busy to the end whatever order oneTBB runs the bodies in (grain 1, simple partitioner: one
// body per task).
std::size_t evaluate_episodes(const EvaluationProblem& problem, const Batch& candidates,
                              std::size_t begin, std::size_t end, std::span<EpisodeResult> out,
                              std::span<const std::size_t> expected_steps) {
  const std::size_t cases = problem.cases.size();
  detail::SliceTasks tasks{begin, end, cases, 1, begin, (end - begin) * cases};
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
          const std::size_t i = tasks.begin + task / tasks.cases, j = task % tasks.cases;
          out[(i - tasks.begin) * tasks.cases + j] =
              evaluate_episode(problem, candidates.row(i), problem.cases[j]);
        }
        happens_before(out.data());
      },
      tbb::simple_partitioner());
  happens_after(out.data());
  std::size_t steps = 0;
  for (const EpisodeResult& e : out) steps += e.steps;
  return steps;
}

// With lanes: each scenario's candidates in one queue, the longest expected first (ties in
// slice order), and as many lane runners as the arena has threads (no more than the lanes the
// slice fills), each taking the queues in turn from its own first one, so that the threads share
// every queue to its end and a lane whose episode ended takes the next candidate at once.
std::size_t evaluate_on_lanes(const EvaluationProblem& problem, const Batch& candidates,
                              std::size_t begin, std::size_t end, std::span<EpisodeResult> out,
                              std::span<const std::size_t> expected_steps) {
  const std::size_t cases = problem.cases.size(), n = end - begin;
  const bool forecast = expected_steps.size() == n * cases;
  std::vector<std::vector<std::size_t>> orders(cases);
  for (std::size_t j = 0; j < cases; ++j) {
    std::vector<std::size_t>& order = orders[j];
    order.resize(n);
    std::iota(order.begin(), order.end(), begin);
    if (forecast)
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return expected_steps[(a - begin) * cases + j] > expected_steps[(b - begin) * cases + j];
      });
  }
  std::vector<std::atomic<std::size_t>> counters(cases);
  const std::size_t threads = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  const std::size_t runners =
      std::max<std::size_t>(1, std::min(threads, (n * cases + kLaneWidth - 1) / kLaneWidth));
  std::vector<std::size_t> paid(runners, 0);
  happens_before(out.data());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, runners, 1),
      [&problem, &candidates, out, begin, cases, orders = orders.data(), next = counters.data(),
       paid = paid.data()](const tbb::blocked_range<std::size_t>& range) {
        happens_after(out.data());
        for (std::size_t runner = range.begin(); runner != range.end(); ++runner)
          for (std::size_t m = 0; m < cases; ++m) {
            const std::size_t j = (runner + m) % cases;
            paid[runner] +=
                detail::evaluate_queue(problem, candidates, begin, orders[j], next[j], j, out);
          }
        happens_before(out.data());
      },
      tbb::simple_partitioner());
  happens_after(out.data());
  std::size_t total = 0;
  for (std::size_t p : paid) total += p;
  return total;
}

}  // namespace

std::size_t evaluate_slice(const EvaluationProblem& problem, const Batch& candidates,
                           std::size_t begin, std::size_t end, std::span<EpisodeResult> out,
                           std::span<const std::size_t> expected_steps) {
  const std::size_t cases = problem.cases.size();
  if (begin > end || end > candidates.size() || out.size() != (end - begin) * cases)
    throw std::invalid_argument("evaluate_slice: candidates [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ") of " + std::to_string(candidates.size()) +
                                " with " + std::to_string(cases) + " scenarios do not fill " +
                                std::to_string(out.size()) + " episodes");
  if (begin == end || cases == 0) return 0;
  if (problem.lanes && lanes_available(problem))
    return evaluate_on_lanes(problem, candidates, begin, end, out, expected_steps);
  return evaluate_episodes(problem, candidates, begin, end, out, expected_steps);
}

}  // namespace tuner
