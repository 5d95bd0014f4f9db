#pragma once
// What a finished run warns about, one line each (printed and in the report's `warnings`): a
// tuned gain at the edge of its box, a response that nearly falls.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gain_layout.hpp"
#include "tuner/episode.hpp"
#include "tuner/evaluator.hpp"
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

// How far the best candidate's cost on the scalar path may be from the search's on lanes,
// relative. Lanes agree with the scalar path to rounding (twsb's vector sin and cos by an ulp or
// two), about 1e-13 over an ordinary episode; a stiff high-gain loop amplifies that (the default
// run's best, l1_theta 4696 and 2051 V, differs by 1.05e-5). A lane plugin that keeps a
// candidate's state into the next, or computes other physics, moves it by 0.4 % to 16 % in the
// cases tried (tests/faults: 0.5 %).
inline constexpr double kLaneAgreement = 1e-3;

// The best candidate's cost again on the scalar path (every case of `searched`, which knows
// nothing of lanes) against `best_cost` from a search on lanes: a line when they differ by more
// than kLaneAgreement. Such a run had a lane plugin that disagrees with its scalar code, or
// carries one candidate's state into the next (a ControllerLanes::set_gains that does not restart
// its lane), and does not reproduce at another thread count. Empty when they agree, when the
// search ran no lanes, or when the cost is not finite.
std::string lane_agreement_warning(const EvaluationProblem& searched,
                                   std::span<const double> best_gains, double best_cost);

// For each scenario whose episode completed with max |w| of the terminal state w within 10 % of
// its terminal limit (none for a plant without terminal condition).
std::vector<std::string> near_fall_warnings(std::span<const Scenario> scenarios,
                                            std::span<const EpisodeResult> episodes,
                                            const PlantShape& shape);

}  // namespace tuner::app
