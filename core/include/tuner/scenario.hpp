#pragma once
// A scenario: what the plant is asked to do, under which plant conditions, for how long.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tuner/export.hpp"
#include "tuner/plant.hpp"
#include "tuner/reference_profile.hpp"
#include "tuner/state.hpp"

namespace tuner {

struct TUNER_CORE_EXPORT Scenario {
  std::string name;
  std::string source = "built-in";  // where it came from, for error messages
  ReferenceProfile reference;
  // Plant parameters this scenario sets (payload, force pulse, terminal limit...), applied over
  // the plant's configuration; the controller's model never sees them.
  std::vector<std::pair<std::string, double>> plant_overrides;
  double duration = 10.0;  // s
  double dt = 1e-3;        // s
  // s(0), of the plant's size; empty until the engine fits it to the plant (zeros).
  State initial;
  // |s[terminal state]| >= this ends the episode (PlantShape::terminal); the engine sets it from
  // the plant parameter the terminal condition names, after the scenario's overrides. +inf: the
  // plant has no terminal condition.
  double terminal_limit = std::numeric_limits<double>::infinity();

  // Number of integration steps: duration / dt, rounded to the nearest integer.
  std::size_t steps() const;
};

// The generic scenarios every plant has: a unit step and a sine of the tracked output.
TUNER_CORE_EXPORT const std::vector<Scenario>& generic_scenarios();

// A scenario by name: a generic one, or one the plant offers (PlantShape::scenarios); throws
// UsageError listing the names that exist for this plant.
TUNER_CORE_EXPORT Scenario named_scenario(const std::string& name, const PlantShape& shape);

// Throws UsageError naming `where` if a field is out of range (dt, duration, reference...).
TUNER_CORE_EXPORT void validate(const Scenario& scenario, const std::string& where);

// The scenario against the plant: its initial state fitted to the plant's size (zeros if none
// was given) and checked (size, finite, inside the terminal limit). Throws UsageError naming
// `where`.
TUNER_CORE_EXPORT void fit_to_plant(Scenario& scenario, const PlantShape& shape,
                                    const std::string& where);

}  // namespace tuner
