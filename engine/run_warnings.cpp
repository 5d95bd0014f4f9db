#include "run_warnings.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/format.hpp"

namespace tuner::app {

std::pair<double, double> widened_box(double lower, double upper, bool widen_lower,
                                      bool widen_upper, bool log_scale) {
  const double span = upper - lower;
  // A box on one side of 0 holds a quantity of one sign (a limit, a rate): the hint keeps it
  // there, a decade towards 0, rather than crossing 0 (weight_limit [1, 1e4] -> [0.1, 1e4]).
  if (widen_lower)
    lower = log_scale || (lower > 0.0 && lower - span <= 0.0) ? lower / 10.0 : lower - span;
  if (widen_upper)
    upper = log_scale                              ? upper * 10.0
            : (upper < 0.0 && upper + span >= 0.0) ? upper / 10.0
                                                   : upper + span;
  return {lower, upper};
}

std::vector<std::string> edge_warnings(const GainLayout& layout,
                                       std::span<const double> best_search) {
  std::vector<std::string> out;
  const SearchSpace& space = layout.space();
  const Box& box = space.search_box();
  for (std::size_t j = 0; j < best_search.size() && j < box.dim(); ++j) {
    const double width = box.upper[j] - box.lower[j];
    const bool at_lower = best_search[j] - box.lower[j] <= kEdgeFraction * width;
    const bool at_upper = box.upper[j] - best_search[j] <= kEdgeFraction * width;
    if (!at_lower && !at_upper) continue;
    const ParameterSpec& spec = layout.all()[layout.free_indices()[j]];
    if (spec.cancels_out) continue;  // the law does not depend on it: any value is as good
    const Box& natural = space.natural_box();
    const auto [lower, upper] =
        widened_box(natural.lower[j], natural.upper[j], at_lower, at_upper, space.is_log(j));
    const std::string& name = spec.name;
    out.push_back("gain " + name + " = " + format_number(space.to_natural(j, best_search[j])) +
                  " is within 0.5 % of its " + (at_lower ? "lower" : "upper") + " bound " +
                  format_number(at_lower ? natural.lower[j] : natural.upper[j]) +
                  " (the optimum may lie outside): widen it with --bounds " + name + "=" +
                  format_number(lower) + ":" + format_number(upper));
  }
  return out;
}

std::string lane_agreement_warning(const EvaluationProblem& searched,
                                   std::span<const double> best_gains, double best_cost) {
  if (!searched.lanes || !std::isfinite(best_cost) || !lanes_available(searched)) return {};
  BatchResult scalar;
  for (const ScenarioCase& c : searched.cases)
    scalar.episodes.push_back(evaluate_episode(searched, best_gains, c));
  combine_costs(searched, scalar);
  const double cost = scalar.costs.at(0);
  const double difference = std::abs(cost - best_cost) / std::max(std::abs(best_cost), 1e-300);
  if (difference <= kLaneAgreement) return {};
  return "the best candidate's cost on the scalar path is " + format_number(cost) +
         " where the search on lanes gave " + format_number(best_cost) + " (relative difference " +
         format_number(difference) +
         "): a lane plugin disagrees with its scalar code or carries one candidate's state into "
         "the next (ControllerLanes::set_gains must restart its lane), and this run will not "
         "reproduce at another thread count; compare with --lanes off";
}

std::vector<std::string> near_fall_warnings(std::span<const Scenario> scenarios,
                                            std::span<const EpisodeResult> episodes,
                                            const PlantShape& shape) {
  std::vector<std::string> out;
  if (!shape.terminal) return out;
  const Quantity& w = shape.states.at(shape.terminal->state);
  const std::string unit = w.unit.empty() ? "" : " " + w.unit;
  for (std::size_t i = 0; i < scenarios.size() && i < episodes.size(); ++i) {
    const double peak = episodes[i].metrics.max_abs_watched;
    const double limit = scenarios[i].terminal_limit;
    if (episodes[i].status != EpisodeStatus::completed || peak < kNearFallFraction * limit)
      continue;
    out.push_back("scenario " + scenarios[i].name + ": max |" + w.name + "| " +
                  format_number(peak) + unit + " is within 10 % of its terminal limit " +
                  shape.terminal->limit_parameter + " = " + format_number(limit) + unit +
                  " (a constraint such as --constraint max_abs_" + w.name +
                  "<=" + format_number(0.6 * limit) + " keeps a margin)");
  }
  return out;
}

}  // namespace tuner::app
