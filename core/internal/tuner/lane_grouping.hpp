#pragma once
// The order in which the lanes take a batch's candidates. A lane takes the next candidate as soon
// as its episode ends, so what the lanes pay beyond the candidates' own steps is the end of the
// batch, when the queue is empty and the last episodes run with idle lanes beside them: short
// if the long episodes started first. Candidates near one another in the search space run about
// as long (a nest's new egg lands near it, a particle moves a little, a swarm closes in), so each
// candidate is forecast by its nearest neighbour among the last kForecastMemory candidates
// evaluated (each search coordinate scaled by its range among them), whatever the optimizer and
// the batch size, and the batch is arranged by that forecast, longest first.
//
// Every lane computes its own candidate only, so the order changes what the lanes pay, never a
// result.
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "tuner/evaluator.hpp"
#include "tuner/export.hpp"

namespace tuner::detail {

// The candidates a forecast remembers: a few batches of a usual swarm, and a nearest-neighbour
// search over them costs well under a microsecond per candidate against an episode's hundreds.
inline constexpr std::size_t kForecastMemory = 512;

class TUNER_CORE_EXPORT LaneGrouping {
 public:
  // The batch to evaluate in place of `candidates`: its rows in grouping order when the problem
  // runs lanes and candidates of the same dimension were evaluated before, else `candidates`
  // itself. Valid until the next call.
  const Batch& arrange(const EvaluationProblem& problem, const Batch& candidates);
  // The arranged batch's expected steps, in evaluate_slice's layout (episode k * cases + j);
  // empty without a forecast.
  std::span<const std::size_t> expected_steps() const { return expected_; }
  // After the arranged batch was evaluated into result.episodes (in its order): the episodes back
  // in the order of the candidates arrange() was given, which join what the next batches are
  // forecast from.
  void finish(const EvaluationProblem& problem, BatchResult& result);
  // A new problem: no forecast, and whether it runs lanes is asked again.
  void reset();
  // What the forecast is made from, as a checkpoint keeps it, and given back on resuming, so
  // that the resumed run orders its batches as the uninterrupted one did.
  const LaneForecast& forecast() const { return seen_; }
  void set_forecast(LaneForecast forecast);

 private:
  // Each candidate's forecast steps (candidate-major, `cases` each); empty without a memory.
  std::vector<std::size_t> forecast_steps(const Batch& candidates, std::size_t cases) const;

  std::optional<bool> runs_lanes_;
  LaneForecast seen_;               // the last candidates evaluated, the oldest first
  Batch given_;                     // arrange()'s candidates, in their order
  std::vector<std::size_t> order_;  // order_[k]: the candidate in arranged row k
  std::vector<std::size_t> expected_;
  Batch arranged_;
  bool rearranged_ = false;
};

}  // namespace tuner::detail
