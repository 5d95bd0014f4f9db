#pragma once
// What the summary tells of the input a result needs: its peaks, applied and commanded, and a
// plant that limits none (twsb's default: gains asking 2 kV of a motor would be certified).
#include <string>
#include <vector>

#include "tuner/episode.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::app {

// "max |Va| 24 V applied, 31.2 V commanded".
std::string input_figures(const EpisodeMetrics& metrics, const PlantShape& shape);

// For the scenarios whose plant does not limit its input: one line with the largest input
// commanded there and how to give it a limit ("Va peaked at 2051 V (scenario 'step'); the plant
// has no input limit: --set Vmax=LIMIT for a real actuator"); "" when every plant limits it.
// `episodes` has one per case.
std::string no_input_limit_line(const std::vector<ScenarioCase>& cases,
                                const std::vector<EpisodeResult>& episodes,
                                const PlantShape& shape);

}  // namespace tuner::app
