#pragma once
// A tune run's second step: the plan (tune_plan.hpp) searched on an evaluator, its best candidate
// simulated again and its report put together. What happens meanwhile goes to an observer:
// progress, every batch and iteration, every checkpoint written, warnings as they arise; and the
// observer's stop flag interrupts the run after the batch in flight.
#include <atomic>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "best_run.hpp"
#include "tune_plan.hpp"
#include "tuner/tuning.hpp"
#include "warm_start.hpp"

namespace tuner::app {

// What a progress display is told of the search it follows.
struct ProgressPlan {
  bool quiet = false;  // --quiet
  std::size_t iterations = 0, evaluations = 0, scenarios = 0;
  std::size_t steps_per_evaluation = 0;  // the integration steps of a candidate that stays up
};

class TuneProgress {
 public:
  virtual ~TuneProgress() = default;
  // After every iteration; steps_done: the integration steps of the run so far.
  virtual void update(const HistoryEntry& entry, std::size_t steps_done) = 0;
  virtual void finish() = 0;  // the search has ended
};

// Told what a run does as it does it, on the thread that runs the tuning loop; every member does
// nothing unless overridden.
class TuneObserver {
 public:
  virtual ~TuneObserver() = default;
  // The display of the search's progress; none: nothing shown.
  virtual std::unique_ptr<TuneProgress> progress(const ProgressPlan&) { return nullptr; }
  // After every evaluated batch (its checkpoint record kept).
  virtual void batch_evaluated() {}
  // After every iteration, with its history entry as the report holds it.
  virtual void iteration_ended(const nlohmann::json&) {}
  // After the checkpoint file has been written at the end of an iteration: `state` is what a
  // resume from it starts with.
  virtual void checkpoint_written(const std::filesystem::path&, const TuningResult&) {}
  // A warning as it arises (the start rows the first batch left out); it is in the report too.
  virtual void warning(const std::string&) {}
  // Set by another thread: the run ends after the batch in flight with status interrupted.
  virtual const std::atomic<bool>* stop() const { return nullptr; }
};

// The search as it ended.
struct SearchRun {
  TuningResult result;
  int threads = 0;
  std::string backend;
  nlohmann::json evaluator;  // the report's "evaluator"
  bool lanes = false;        // the search ran lane groups
  StartOutcome start;        // the start rows the first batch left out (none checked on a resume)
};

// The wall time of the run's steps around the search (the report's timing; docs/benchmarks.md
// puts them together with the search's own).
struct RunPhases {
  double setup_s = 0.0;  // from planning to the first batch's ask
  double best_s = 0.0;   // the re-simulation of the best candidate
};

struct TuneOutcome {
  SearchRun search;
  BestRun best;
  std::vector<std::string> warnings;  // the plan's, the search's and the best candidate's
  RunPhases phases;
  nlohmann::json report;  // the report document (tune_report.hpp)
};

// The run's evaluator, prepared with the plan's problem: oneTBB, or MPI over the job's ranks
// (PlanHooks::mpi; its prepare sends the description to the workers); with the margin
// constraints when the request has them. `err`: the warning that --threads asks for more cores
// than the run may use.
std::unique_ptr<Evaluator> make_evaluator(const TunePlan& plan, std::ostream* err);

// Searches the plan on `evaluator` (from make_evaluator, or any evaluator prepared with the
// plan's description): a --resume's checkpoint replayed first, the --checkpoint file written
// after every iteration; then the best candidate simulated again and the report put together.
// Writes no report file. Throws UsageError for a checkpoint of another run.
TuneOutcome run(TunePlan& plan, Evaluator& evaluator, TuneObserver& observer);

}  // namespace tuner::app
