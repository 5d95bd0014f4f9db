#pragma once
// Which candidates of a batch share a lane group. A group steps all kLaneWidth lanes until its
// longest episode ends, so a group of one candidate that stays up and seven that fall early pays
// eight whole episodes for one (the default run's lanes did 29 % useful work in slot order). An
// optimizer's candidate i of one batch is mostly the successor of its candidate i of the last ones
// (a particle, a nest), and so about as long; a nest whose new egg fell stays as it was, and its
// next egg lands near it again, so a slot is forecast by the longer of its last two episodes.
// Ordered by that forecast, longest first, candidates of like length share a group.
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

class TUNER_CORE_EXPORT LaneGrouping {
 public:
  // The batch to evaluate in place of `candidates`: its rows in grouping order when the problem
  // runs lanes and the previous batch had the same size, else `candidates` itself. Valid until
  // the next call.
  const Batch& arrange(const EvaluationProblem& problem, const Batch& candidates);
  // The arranged batch's expected steps, in evaluate_slice's layout (episode k * cases + j);
  // empty without a forecast.
  std::span<const std::size_t> expected_steps() const { return expected_; }
  // After the arranged batch was evaluated into result.episodes (in its order): the lane steps
  // its groups paid, then the episodes back in the order of the candidates arrange() was given,
  // whose steps are the next batch's forecast.
  void finish(const EvaluationProblem& problem, BatchResult& result);
  // A new problem: no forecast, and whether it runs lanes is asked again.
  void reset();
  // What the forecast is made from (the steps of the last two batches, each in its candidates'
  // order, the older first), as a checkpoint keeps it, and given back on resuming, so that the
  // resumed run forms the groups the uninterrupted one did.
  const std::vector<std::vector<std::size_t>>& recent_steps() const { return recent_; }
  void set_recent_steps(std::vector<std::vector<std::size_t>> steps);

 private:
  std::optional<bool> runs_lanes_;
  std::vector<std::vector<std::size_t>> recent_;  // at most two batches' steps, the last at back
  std::vector<std::size_t> order_;                // order_[k]: the candidate in arranged row k
  std::vector<std::size_t> expected_;
  Batch arranged_;
  bool rearranged_ = false;
};

}  // namespace tuner::detail
