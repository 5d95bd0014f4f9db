#pragma once
// The result's local stability (docs/controllers.md, "Stability margins"): the controller's
// linearization at the operating point, if it offers one, closed with the model plant's, its
// spectral abscissa and margins at the plant input. They do not depend on the scenario: the
// report keeps them once, under `stability`, and the summary prints one line.
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "tuner/constraint.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/stability_margins.hpp"

namespace tuner::app {

struct ResultStability {
  bool offered = false;  // the controller offers a linearization
  std::optional<ControllerLinearization> controller;
  LinearModel plant;
  std::optional<StabilityMargins> margins;
  std::string error;  // why the linearization failed for these gains (empty otherwise)
};

// For `gains` as the problem's controller takes them (the searched, free gains), with the
// problem's model plant and its first scenario's dt.
ResultStability result_stability(const EvaluationProblem& problem, std::span<const double> gains);

// The report's `stability` object: offered, and when there are margins spectral_abscissa,
// gain_margin_db {upper, lower} (null: infinite), phase_margin_deg (null: no crossover),
// disk_margin, and the linearization (plant A, B; controller Ac, Bc, Cc, Dc) they come from.
// With margin constraints, `constraints`: each one's constraint, metric, bound, value (null:
// infinite), violation and holds.
nlohmann::json stability_json(const ResultStability& stability,
                              std::span<const Constraint> constraints = {});

// "stability at the operating point: spectral abscissa -0.81 1/s, gain margin -6.3 dB / +inf dB,
// phase margin 61.2 deg, disk margin 0.72", or that the controller offers no linearization.
std::string stability_line(const ResultStability& stability);

}  // namespace tuner::app
