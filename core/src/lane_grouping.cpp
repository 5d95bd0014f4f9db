#include "tuner/lane_grouping.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace tuner::detail {

std::vector<std::size_t> LaneGrouping::forecast_steps(const Batch& candidates,
                                                      std::size_t cases) const {
  const std::size_t dim = candidates.dim();
  if (seen_.steps.empty() || seen_.dim != dim || seen_.cases != cases) return {};
  const std::size_t known = seen_.steps.size() / cases;
  // Each coordinate over its range among the known candidates, so that no gain's units decide
  // the distance; a coordinate they all share counts for nothing.
  std::vector<double> lower(dim, std::numeric_limits<double>::infinity());
  std::vector<double> upper(dim, -std::numeric_limits<double>::infinity());
  for (std::size_t r = 0; r < known; ++r)
    for (std::size_t d = 0; d < dim; ++d) {
      lower[d] = std::min(lower[d], seen_.rows[r * dim + d]);
      upper[d] = std::max(upper[d], seen_.rows[r * dim + d]);
    }
  std::vector<double> scale(dim, 0.0);
  for (std::size_t d = 0; d < dim; ++d)
    if (upper[d] > lower[d]) scale[d] = 1.0 / (upper[d] - lower[d]);
  std::vector<std::size_t> steps(candidates.size() * cases);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const std::span<const double> row = candidates.row(i);
    // The nearest, the latest of equals (the newest first, strictly nearer only).
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t which = known - 1;
    for (std::size_t r = known; r-- > 0;) {
      double distance = 0.0;
      for (std::size_t d = 0; d < dim; ++d) {
        const double t = (row[d] - seen_.rows[r * dim + d]) * scale[d];
        distance += t * t;
      }
      if (distance < nearest) {
        nearest = distance;
        which = r;
      }
    }
    std::copy_n(seen_.steps.begin() + static_cast<std::ptrdiff_t>(which * cases), cases,
                steps.begin() + static_cast<std::ptrdiff_t>(i * cases));
  }
  return steps;
}

const Batch& LaneGrouping::arrange(const EvaluationProblem& problem, const Batch& candidates) {
  if (!runs_lanes_) runs_lanes_ = problem.lanes && lanes_available(problem);
  const std::size_t cases = problem.cases.size(), n = candidates.size();
  expected_.clear();
  rearranged_ = false;
  given_.resize(0, candidates.dim());  // none left from a batch whose evaluation threw
  if (!*runs_lanes_ || cases == 0 || n == 0) return candidates;
  given_ = candidates;
  const std::vector<std::size_t> forecast = forecast_steps(candidates, cases);
  if (forecast.empty()) return candidates;
  rearranged_ = true;
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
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
  const bool lanes = runs_lanes_.value_or(false);
  if (rearranged_) {
    std::vector<EpisodeResult> in_order(result.episodes.size());
    for (std::size_t k = 0; k < order_.size(); ++k)
      for (std::size_t j = 0; j < cases; ++j)
        in_order[order_[k] * cases + j] = std::move(result.episodes[k * cases + j]);
    result.episodes = std::move(in_order);
  }
  if (!lanes || cases == 0 || given_.size() == 0 || result.episodes.size() != given_.size() * cases)
    return;
  const std::size_t dim = given_.dim();
  if (seen_.dim != dim || seen_.cases != cases) seen_ = {dim, cases, {}, {}};
  for (std::size_t i = 0; i < given_.size(); ++i) {
    const std::span<const double> row = given_.row(i);
    seen_.rows.insert(seen_.rows.end(), row.begin(), row.end());
    for (std::size_t j = 0; j < cases; ++j)
      seen_.steps.push_back(result.episodes[i * cases + j].steps);
  }
  const std::size_t known = seen_.steps.size() / cases;
  if (known > kForecastMemory) {
    const std::size_t drop = known - kForecastMemory;
    seen_.rows.erase(seen_.rows.begin(),
                     seen_.rows.begin() + static_cast<std::ptrdiff_t>(drop * dim));
    seen_.steps.erase(seen_.steps.begin(),
                      seen_.steps.begin() + static_cast<std::ptrdiff_t>(drop * cases));
  }
  given_.resize(0, dim);
}

void LaneGrouping::reset() {
  runs_lanes_.reset();
  seen_ = {};
}

void LaneGrouping::set_forecast(LaneForecast forecast) {
  const bool whole =
      forecast.dim > 0 && forecast.cases > 0 &&
      forecast.rows.size() / forecast.dim == forecast.steps.size() / forecast.cases &&
      forecast.rows.size() % forecast.dim == 0 && forecast.steps.size() % forecast.cases == 0;
  seen_ = whole ? std::move(forecast) : LaneForecast{};
}

}  // namespace tuner::detail
