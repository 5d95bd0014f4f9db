#include "run_warnings.hpp"

#include "tuner/format.hpp"

namespace tuner::app {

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
    // Widen the side it touches: by one decade on a log scale, by the box's width otherwise.
    const Box& natural = space.natural_box();
    const double span = natural.upper[j] - natural.lower[j];
    double lower = natural.lower[j], upper = natural.upper[j];
    if (at_lower) lower = space.is_log(j) ? lower / 10.0 : lower - span;
    if (at_upper) upper = space.is_log(j) ? upper * 10.0 : upper + span;
    const std::string& name = layout.all()[layout.free_indices()[j]].name;
    out.push_back("gain " + name + " = " + format_number(space.to_natural(j, best_search[j])) +
                  " is within 0.5 % of its " + (at_lower ? "lower" : "upper") + " bound " +
                  format_number(at_lower ? natural.lower[j] : natural.upper[j]) +
                  " (the optimum may lie outside): widen it with --bounds " + name + "=" +
                  format_number(lower) + ":" + format_number(upper));
  }
  return out;
}

std::vector<std::string> near_fall_warnings(std::span<const Scenario> scenarios,
                                            std::span<const EpisodeResult> episodes) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scenarios.size() && i < episodes.size(); ++i) {
    const double tilt = episodes[i].metrics.max_abs_theta;
    if (episodes[i].status != EpisodeStatus::completed ||
        tilt < kNearFallFraction * scenarios[i].theta_fall)
      continue;
    out.push_back("scenario " + scenarios[i].name + ": max |theta| " + format_number(tilt) +
                  " rad is within 10 % of the fall angle " +
                  format_number(scenarios[i].theta_fall) +
                  " rad (a constraint such as --constraint max_abs_theta<=" +
                  format_number(0.6 * scenarios[i].theta_fall) + " keeps a margin)");
  }
  return out;
}

}  // namespace tuner::app
