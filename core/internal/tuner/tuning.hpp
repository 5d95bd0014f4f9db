#pragma once
// The tuning loop: ask a batch, evaluate it, tell the costs, until a budget runs out.
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tuner/batch_check.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/export.hpp"
#include "tuner/optimizer.hpp"

namespace tuner {

struct TuningBudget {
  // 0: no limit besides the optimizer's iterations. Never exceeded: a batch that would take the
  // count past it is not evaluated and the run stops (stop_reason "evaluations") short of it.
  std::size_t max_evaluations = 0;
  std::optional<double> target_cost;  // stop once the best cost is at or below it
  double time_limit_s = 0.0;          // 0: none; checked at iteration boundaries
};

struct HistoryEntry {
  std::size_t iteration = 0;    // 0 = the initial population
  std::size_t evaluations = 0;  // candidates evaluated so far
  double best_cost = 0.0;       // best so far (never rises)
  double iteration_best = 0.0;  // best of this iteration's candidates
  double mean_cost = 0.0;       // mean of this iteration's candidates
  std::size_t fallen = 0;       // this iteration's candidates with a fall in some scenario
  double wall_s = 0.0;          // since the start of the run
};

// failed: every episode of the run failed (a plugin fault, not a fall), so the best gains are no
// result; failures[0] says why. A run stopped by `stop` is interrupted whatever its episodes did.
enum class TuningStatus { completed, interrupted, failed };
TUNER_CORE_EXPORT const char* to_string(TuningStatus status);

struct TuningResult {
  TuningStatus status = TuningStatus::completed;
  std::string stop_reason;  // "iterations", "evaluations", "target_cost", "time_limit", ...
  std::vector<HistoryEntry> history;
  std::vector<double> best_gains;
  double best_cost = 0.0;
  std::size_t evaluations = 0;        // candidates
  std::size_t episodes = 0;           // candidates x scenarios
  std::size_t failed_episodes = 0;    // an exception or a non-finite value in a plugin
  std::vector<std::string> failures;  // the first few failure messages
  std::size_t steps = 0;              // integration steps over all episodes
  std::size_t lane_steps = 0;         // what they cost on lanes (BatchResult::lane_steps)
  // The evaluator's lane forecast at the end of the last iteration (Evaluator::lane_forecast):
  // a checkpoint keeps it, and a resumed run starts from it.
  LaneForecast lane_forecast;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  // Of wall_s, the time in Evaluator::evaluate_batch; the rest is the loop's serial part (the
  // optimizer's ask and tell, the batch checks, the bookkeeping and the callbacks).
  double evaluation_s = 0.0;
};

struct TuningCallbacks {
  // After every evaluated batch, with its candidates and costs (a checkpoint records them).
  std::function<void(const Batch&, std::span<const double>)> on_batch;
  // After every completed iteration, with the run so far.
  std::function<void(const HistoryEntry&, const TuningResult&)> on_iteration;
};

// Runs the optimizer to the end of its iterations or of the budget, on `evaluator`'s problem
// (prepared before: Evaluator::prepare). `stop`, when set by another
// thread (a signal handler), ends the run after the batch in flight with status interrupted.
// `resume` continues a run whose optimizer has been brought to the state of its last completed
// iteration (history, best, counters and times carry on from it).
//
// Every batch is checked against `space` before it is evaluated, and iteration() must advance
// (batch_check.hpp): a RunError naming the optimizer ends the run otherwise, as it does when the
// optimizer finishes without a single candidate evaluated. A problem with no scenario, or a budget
// below the optimizer's first batch, is a UsageError; an evaluator not prepared, a
// std::logic_error. What the optimizer throws propagates.
TUNER_CORE_EXPORT TuningResult tune(Optimizer& optimizer, const BatchSpec& space,
                                    Evaluator& evaluator, const TuningBudget& budget,
                                    const TuningCallbacks& callbacks = {},
                                    const std::atomic<bool>* stop = nullptr,
                                    const TuningResult* resume = nullptr);

}  // namespace tuner
