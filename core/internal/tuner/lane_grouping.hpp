#pragma once
// Which candidates of a batch share a lane group. A group steps all kLaneWidth lanes until its
// longest episode ends, so a group of one candidate that stays up and seven that fall early pays
// eight whole episodes for one (the default run's lanes did 29 % useful work in slot order).
// Candidates near one another in the search space run about as long (a nest's new egg lands near
// it, a particle moves a little, a swarm closes in), so each candidate is forecast by its nearest
// neighbour among the last kForecastMemory candidates evaluated (each search coordinate scaled by
// its range among them), whatever the optimizer and the batch size. Ordered by that forecast,
// longest first, candidates of like length share a group.
//
// Every lane of a group computes its own candidate only, so the order changes what the lanes
// pay, never a result: each backend arranges the batch the same way from the same previous
// results, so the groups, like the results, are the same at any thread or rank count.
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
  // After the arranged batch was evaluated into result.episodes (in its order): the lane steps
  // its groups paid, then the episodes back in the order of the candidates arrange() was given,
  // which join what the next batches are forecast from.
  void finish(const EvaluationProblem& problem, BatchResult& result);
  // A new problem: no forecast, and whether it runs lanes is asked again.
  void reset();
  // What the forecast is made from, as a checkpoint keeps it, and given back on resuming, so
  // that the resumed run forms the groups the uninterrupted one did.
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
