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
