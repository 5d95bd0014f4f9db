#pragma once
// The MPI evaluator: rank 0 hands out slices of a batch's candidates to the workers (and, unless
// told otherwise, evaluates slices itself); the episodes come back by candidate index and rank 0
// combines the costs serially, so the result is the one-process one at any rank count.
//
// Per batch only the slice's candidates go out (their doubles) and only its episodes come back.
// Each rank evaluates a slice on its own oneTBB arena of `threads` threads.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <utility>

#include "tuner/evaluator.hpp"
#include "tuner/lane_grouping.hpp"
#include "tuner/mpi/work_queue.hpp"
#include "tuner/problem_description.hpp"

namespace tuner::mpi {

// Candidates per slice: a multiple of lane_group_size() (so that the lanes start full); about
// eight slices per evaluating rank, so that uneven episodes balance, but at least two lane widths
// where every evaluating rank still gets a slice, so that a rank's lanes refill. A candidate's
// result does not depend on its slice.
std::size_t slice_size(std::size_t candidates, std::size_t evaluating_ranks);

// Where each candidate of an arranged batch (longest forecast first; `expected_steps` its
// forecast, `cases` per candidate as LaneGrouping::expected_steps gives it) goes among slices of
// `size`: position k of the dealt batch holds arranged row dealt[k]. Each candidate in turn joins
// the slice with the least forecast work so far that has room (the longest-processing-time rule),
// so that the ranks' slices take about as long, and each slice keeps the longest first; in
// contiguous slices the longest candidates would all share the first. Empty (no dealing) without
// a forecast or with a single slice. The deal moves candidates between slices, never a result.
std::vector<std::size_t> deal_slices(std::span<const std::size_t> expected_steps, std::size_t cases,
                                     std::size_t candidates, std::size_t size);

struct MpiEvaluatorInfo {
  int ranks = 1;
  std::vector<std::string> hosts;     // by rank
  std::vector<int> threads_per_rank;  // by rank
  bool root_evaluates = true;
  std::size_t last_batch_bytes_sent = 0, last_batch_bytes_received = 0;
};

class MpiEvaluator : public Evaluator {
 public:
  // `queue` outlives the evaluator. `request`: what a worker needs of the run's request to build
  // its problem (its plugins, its threads; opaque here), sent with the description.
  MpiEvaluator(WorkQueue& queue, int threads, nlohmann::json request = nlohmann::json::object());
  ~MpiEvaluator() override;
  // Builds the local problem and sends the request and the description's JSON to every worker
  // (description_payload), which builds its own from the plugins it loads and answers with its
  // thread count, or a failure (another plugin version, a plugin missing) that is thrown here as
  // RunError naming rank and host.
  void prepare(const PluginRegistry& registry, const ProblemDescription& description) override;
  // Workers cannot receive a problem built from objects: UsageError.
  void prepare_local(EvaluationProblem problem) override;
  void evaluate_batch(const Batch& candidates, BatchResult& result) override;
  // Rank 0's own jobs (the best candidate's re-simulation) on its arena.
  void run_jobs(std::span<const std::function<void()>> jobs) override;
  LaneForecast lane_forecast() const override { return grouping_.forecast(); }
  void set_lane_forecast(LaneForecast forecast) override {
    grouping_.set_forecast(std::move(forecast));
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
  nlohmann::json request_;
  std::unique_ptr<class Arena> arena_;
  detail::LaneGrouping grouping_;  // the lane groups, as the oneTBB backend forms them
  Batch dealt_;                    // the arranged batch dealt to the slices (deal_slices)
  std::vector<EpisodeResult> undealt_;
  MpiEvaluatorInfo info_;
};

// A worker's side. `setup(payload, problem)` builds this rank's problem from rank 0's setup
// payload, points `problem` at it and returns the threads rank 0 asks of this rank (0: its
// share of its host's cores), or throws (sent back to rank 0 as a failure). The rank's oneTBB
// arena is made at setup with those threads, so a worker takes them from rank 0, never from
// its own command line. Serves until rank 0 says quit.
using SetupHandler =
    std::function<int(std::span<const char> setup, const EvaluationProblem*& problem)>;
void serve_evaluations(Session& session, const SetupHandler& setup);

// The setup payload of a run from a problem description: {"request": what a worker needs of
// the run's request, "problem": the description}, as JSON text.
Bytes description_payload(const nlohmann::json& request, const ProblemDescription& description);
// A description payload read back (`where` names it in errors): the request and the description.
std::pair<nlohmann::json, ProblemDescription> read_description_payload(std::span<const char> setup,
                                                                       const std::string& where);

}  // namespace tuner::mpi
