// Independent jobs of one process: in order, or in parallel on the calling thread's arena. Either
// way every job runs to its end and the exception of the first that threw is the one rethrown,
// so what a caller sees does not depend on which thread finished first.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <exception>
#include <vector>

#include "thread_annotations.hpp"
#include "tuner/evaluator.hpp"

namespace tuner {

namespace {

void run_job(const std::function<void()>& job, std::exception_ptr& error) {
  try {
    job();
  } catch (...) {
    error = std::current_exception();
  }
}

void rethrow_first(const std::vector<std::exception_ptr>& errors) {
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

void Evaluator::run_jobs(std::span<const std::function<void()>> jobs) {
  std::vector<std::exception_ptr> errors(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) run_job(jobs[i], errors[i]);
  rethrow_first(errors);
}

void run_jobs_in_parallel(std::span<const std::function<void()>> jobs) {
  std::vector<std::exception_ptr> errors(jobs.size());
  // One task per job: jobs are whole episodes or frequency scans, far longer than a task.
  // The start and end of the jobs told to ThreadSanitizer (thread_annotations.hpp): the jobs
  // read the caller's state and the caller reads what they wrote.
  detail::happens_before(errors.data());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, jobs.size(), 1),
      // The pointers by value: a worker must not read the caller's stack before happens_after.
      [job = jobs.data(), error = errors.data()](const tbb::blocked_range<std::size_t>& r) {
        detail::happens_after(error);
        for (std::size_t i = r.begin(); i != r.end(); ++i) run_job(job[i], error[i]);
        detail::happens_before(error);
      },
      tbb::simple_partitioner{});
  detail::happens_after(errors.data());
  rethrow_first(errors);
}

}  // namespace tuner
