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
#include "tuner/lane_grouping.hpp"
#include "tuner/mpi/work_queue.hpp"

namespace tuner::mpi {

// Candidates per slice: a multiple of lane_group_size() (so a candidate's lane group depends
// on its row in the arranged batch only, LaneGrouping); about eight slices per evaluating rank, so
// that uneven episodes balance.
std::size_t slice_size(std::size_t candidates, std::size_t evaluating_ranks);

struct MpiEvaluatorInfo {
  int ranks = 1;
  std::vector<std::string> hosts;     // by rank
  std::vector<int> threads_per_rank;  // by rank
  bool root_evaluates = true;
  std::size_t last_batch_bytes_sent = 0, last_batch_bytes_received = 0;
};

class MpiEvaluator : public Evaluator {
 public:
  // `queue` outlives the evaluator.
  MpiEvaluator(WorkQueue& queue, int threads);
  ~MpiEvaluator() override;
  // Builds the local problem and sends the description's JSON to every worker, which builds its
  // own from the plugins it loaded and answers with its thread count, or a failure (another
  // plugin version, a plugin missing) that is thrown here as RunError naming rank and host.
  void prepare(const PluginRegistry& registry, const ProblemDescription& description) override;
  // Workers cannot receive a problem built from objects: UsageError.
  void prepare_local(EvaluationProblem problem) override;
  void evaluate_batch(const Batch& candidates, BatchResult& result) override;
  // Rank 0's own jobs (the best candidate's re-simulation) on its arena.
  void run_jobs(std::span<const std::function<void()>> jobs) override;
  std::vector<std::vector<std::size_t>> lane_forecast() const override {
    return grouping_.recent_steps();
  }
  void set_lane_forecast(std::vector<std::vector<std::size_t>> steps) override {
    grouping_.set_recent_steps(std::move(steps));
  }
  std::string backend() const override { return "mpi"; }
  int threads() const override { return threads_; }
  const MpiEvaluatorInfo& info() const { return info_; }

  // For a caller whose workers hold the problem already (a benchmark): `setup` goes to them
  // as it is, and `problem` is rank 0's copy.
  void prepare_with(EvaluationProblem problem, const Bytes& setup);

 private:
  WorkQueue& queue_;
  int threads_;
  std::unique_ptr<class Arena> arena_;
  detail::LaneGrouping grouping_;  // the lane groups, as the oneTBB backend forms them
  MpiEvaluatorInfo info_;
};

// A worker's side. `setup(payload, problem)` builds this rank's problem from rank 0's setup
// payload and points `problem` at it, or throws (sent back to rank 0 as a failure). Serves
// until rank 0 says quit.
using SetupHandler =
    std::function<void(std::span<const char> setup, const EvaluationProblem*& problem)>;
void serve_evaluations(Session& session, int threads, const SetupHandler& setup);

// The setup handler of a worker that builds its problem from the description's JSON with the
// plugins in `registry` (null: `error` says why this rank has none, and every setup fails).
SetupHandler description_setup(const PluginRegistry* registry, const std::string& error);

}  // namespace tuner::mpi
