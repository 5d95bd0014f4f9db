#include "tuner/lane_grouping.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace tuner::detail {

namespace {

// What a batch's lane groups paid: each group of each scenario steps all of its lanes until its
// longest episode ends. The groups are rows [g*W, (g+1)*W) of the batch as evaluated
// (evaluate_slice); a group that fell back to the scalar path is counted as if it had run on
// lanes (it happens only when a lane plugin throws).
std::size_t lane_steps_paid(std::size_t cases, std::span<const EpisodeResult> episodes,
                            bool lanes) {
  std::size_t paid = 0;
  if (!lanes || cases == 0) {
    for (const EpisodeResult& e : episodes) paid += e.steps;
    return paid;
  }
  const std::size_t candidates = episodes.size() / cases, width = lane_group_size();
  for (std::size_t begin = 0; begin < candidates; begin += width)
    for (std::size_t j = 0; j < cases; ++j) {
      std::size_t longest = 0;
      for (std::size_t i = begin; i < std::min(begin + width, candidates); ++i)
        longest = std::max(longest, episodes[i * cases + j].steps);
      paid += width * longest;
    }
  return paid;
}

}  // namespace

const Batch& LaneGrouping::arrange(const EvaluationProblem& problem, const Batch& candidates) {
  if (!runs_lanes_) runs_lanes_ = problem.lanes && lanes_available(problem);
  const std::size_t cases = problem.cases.size(), n = candidates.size();
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  expected_.clear();
  // Each slot's episodes as long as the longer of its last two, in batches of this size.
  std::vector<std::size_t> forecast;
  for (const std::vector<std::size_t>& steps : recent_)
    if (steps.size() == n * cases) {
      if (forecast.empty()) forecast.assign(steps.size(), 0);
      for (std::size_t k = 0; k < steps.size(); ++k) forecast[k] = std::max(forecast[k], steps[k]);
    }
  rearranged_ = *runs_lanes_ && cases > 0 && n > 0 && !forecast.empty();
  if (!rearranged_) return candidates;
  std::vector<std::size_t> length(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < cases; ++j) length[i] += forecast[i * cases + j];
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  arranged_.resize(n, candidates.dim());
  expected_.resize(n * cases);
  for (std::size_t k = 0; k < n; ++k) {
    std::ranges::copy(candidates.row(order_[k]), arranged_.row(k).begin());
    for (std::size_t j = 0; j < cases; ++j)
      expected_[k * cases + j] = forecast[order_[k] * cases + j];
  }
  return arranged_;
}

void LaneGrouping::finish(const EvaluationProblem& problem, BatchResult& result) {
  const std::size_t cases = problem.cases.size();
  result.lane_steps = lane_steps_paid(cases, result.episodes, runs_lanes_.value_or(false));
  if (rearranged_) {
    std::vector<EpisodeResult> in_order(result.episodes.size());
    for (std::size_t k = 0; k < order_.size(); ++k)
      for (std::size_t j = 0; j < cases; ++j)
        in_order[order_[k] * cases + j] = std::move(result.episodes[k * cases + j]);
    result.episodes = std::move(in_order);
  }
  std::vector<std::size_t> steps(result.episodes.size());
  for (std::size_t k = 0; k < steps.size(); ++k) steps[k] = result.episodes[k].steps;
  if (recent_.size() == 2) recent_.erase(recent_.begin());
  recent_.push_back(std::move(steps));
}

void LaneGrouping::reset() {
  runs_lanes_.reset();
  recent_.clear();
}

void LaneGrouping::set_recent_steps(std::vector<std::vector<std::size_t>> steps) {
  if (steps.size() > 2) steps.erase(steps.begin(), steps.end() - 2);
  recent_ = std::move(steps);
}

}  // namespace tuner::detail
