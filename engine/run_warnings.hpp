#pragma once
// What a finished run warns about, one line each (printed and in the report's `warnings`): a
// tuned gain at the edge of its box, a response that nearly falls.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gain_layout.hpp"
#include "tuner/episode.hpp"
#include "tuner/scenario.hpp"

namespace tuner::app {

// Within this fraction of the box's width (in search coordinates, so of the decades for a
// log-scale gain) of a bound, a gain is "at the edge": the optimum may lie outside.
inline constexpr double kEdgeFraction = 0.005;
// A max |theta| at or above this fraction of the fall angle is "near the fall".
inline constexpr double kNearFallFraction = 0.9;

// The box [lower, upper] widened on the sides asked: by one decade on a log scale, by the box's
// width on a linear one, except that a box on one side of 0 stays there (a decade towards 0).
std::pair<double, double> widened_box(double lower, double upper, bool widen_lower,
                                      bool widen_upper, bool log_scale);

// For each free gain of `best_search` (search coordinates) within kEdgeFraction of a bound,
// unless the controller declares that it cancels out (ParameterSpec::cancels_out): its name,
// value, the bound, and a --bounds that widens that side (widened_box).
std::vector<std::string> edge_warnings(const GainLayout& layout,
                                       std::span<const double> best_search);

// For each scenario whose episode completed with max |w| of the terminal state w within 10 % of
// its terminal limit (none for a plant without terminal condition).
std::vector<std::string> near_fall_warnings(std::span<const Scenario> scenarios,
                                            std::span<const EpisodeResult> episodes,
                                            const PlantShape& shape);

}  // namespace tuner::app
