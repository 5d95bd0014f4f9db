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

// A terminal window resolved to numbers (Scenario::terminal_bounds): s[state] <= lower or
// >= upper ends the episode; `condition` is its index in end_conditions().
struct TerminalBound {
  std::size_t state = 0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  std::size_t condition = 0;
};

struct TUNER_CORE_EXPORT Scenario {
  std::string name;
  std::string source = "built-in";  // where it came from, for error messages
  ReferenceProfile reference;
  // Plant parameters this scenario sets (payload, force pulse, terminal limit...), applied over
  // the plant's configuration; the controller's model never sees them.
  std::vector<std::pair<std::string, double>> plant_overrides;
  double duration = 10.0;  // s
  double dt = 1e-3;        // s
  // s(0), of the plant's size, absolute; empty until the engine fits it to the plant (its
  // operating point).
  State initial;
  // |s[terminal state]| >= this ends the episode (PlantShape::terminal); the engine sets it from
  // the plant parameter the terminal condition names, after the scenario's overrides. +inf: the
  // plant has no terminal condition.
  double terminal_limit = std::numeric_limits<double>::infinity();
  // The plant's terminal windows (PlantShape::terminal_windows) with the plant's values after
  // the scenario's overrides, set by the engine (terminal_bounds()); empty: none.
  std::vector<TerminalBound> terminal_bounds;

  // Number of integration steps: duration / dt, rounded to the nearest integer.
  std::size_t steps() const;
};

// The generic scenarios every plant has, for a plant at rest at zero with a unit default step:
// a unit step and a sine of amplitude 0.5 of the tracked output.
TUNER_CORE_EXPORT const std::vector<Scenario>& generic_scenarios();

// A scenario by name: a generic one, or one the plant offers (PlantShape::scenarios), for this
// plant: starting at its operating point, its reference moved to the operating point's tracked
// value and scaled by its default step. Throws UsageError listing the names that exist.
TUNER_CORE_EXPORT Scenario named_scenario(const std::string& name, const PlantShape& shape);

// Throws UsageError naming `where` if a field is out of range (dt, duration, reference...).
TUNER_CORE_EXPORT void validate(const Scenario& scenario, const std::string& where);

// The scenario against the plant: its initial state fitted to the plant's size (its operating
// point if none was given) and checked (size, finite, inside the terminal limit and the terminal
// bounds). Throws UsageError naming `where`.
TUNER_CORE_EXPORT void fit_to_plant(Scenario& scenario, const PlantShape& shape,
                                    const std::string& where);

// The plant's terminal windows as numbers, for its parameter values (`names`, `values` in
// parameters() order). Throws UsageError naming `where` (the plant and its values' source) for
// a window naming a parameter the plant lacks, a lower bound at or above its upper bound, or an
// operating point outside a window.
TUNER_CORE_EXPORT std::vector<TerminalBound> terminal_bounds(const PlantShape& shape,
                                                             const std::vector<std::string>& names,
                                                             const std::vector<double>& values,
                                                             const std::string& where);

}  // namespace tuner
