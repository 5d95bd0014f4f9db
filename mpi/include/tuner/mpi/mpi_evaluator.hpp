#pragma once
// The MPI evaluator: rank 0 hands out slices of a batch's candidates to the workers (and, unless
// told otherwise, evaluates slices itself); the episodes come back by candidate index and rank 0
// combines the costs serially, so the result is the one-process one at any rank count.
//
// Per batch only the slice's candidates go out (their doubles) and only its episodes come back.
// Each rank evaluates a slice on its own oneTBB arena of `threads` threads.
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "tuner/evaluator.hpp"
#include "tuner/mpi/work_queue.hpp"

namespace tuner::mpi {

// Candidates per slice: lane-group aligned so a candidate's lane group depends on its index in
// the batch only; about four slices per evaluating rank, so that uneven episodes balance.
std::size_t slice_size(std::size_t candidates, std::size_t evaluating_ranks);

// Evaluates candidates [begin, end) in every scenario into `out` on the calling thread's arena:
// what every rank runs on its slice.
void evaluate_range(const EvaluationProblem& problem, const Batch& candidates, std::size_t begin,
                    std::size_t end, std::span<EpisodeResult> out);

struct MpiEvaluatorInfo {
  int ranks = 1;
  std::vector<std::string> hosts;     // by rank
  std::vector<int> threads_per_rank;  // by rank
  bool root_evaluates = true;
  std::size_t last_batch_bytes_sent = 0, last_batch_bytes_received = 0;
};

class MpiEvaluator : public Evaluator {
 public:
  // `queue` outlives the evaluator. `setup` goes to every worker once (what it checks its own
  // problem against); each answers with its thread count or a failure naming what differs.
  MpiEvaluator(WorkQueue& queue, int threads, const Bytes& setup);
  ~MpiEvaluator() override;
  void evaluate_batch(const EvaluationProblem& problem, const Batch& candidates,
                      BatchResult& result) override;
  std::string backend() const override { return "mpi"; }
  int threads() const override { return threads_; }
  const MpiEvaluatorInfo& info() const { return info_; }

 private:
  WorkQueue& queue_;
  int threads_;
  std::unique_ptr<class Arena> arena_;
  MpiEvaluatorInfo info_;
};

// A worker's side: `check_setup(payload)` returns an empty string when this rank's problem is
// rank 0's, or what differs (sent back as a failure). Serves until rank 0 says quit.
void serve_evaluations(Session& session, const EvaluationProblem* problem, int threads,
                       const std::function<std::string(std::span<const char>)>& check_setup);

}  // namespace tuner::mpi
