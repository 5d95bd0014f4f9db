#pragma once
// A scenario: what the robot is asked to do, under which plant conditions, for how long.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tuner/state.hpp"
#include "tuner/export.hpp"

namespace tuner {

// x_d(t). A step holds `amplitude` from `start` on (x_d_dot = 0: the jump itself is not
// differentiated); a sine is amplitude*sin(omega*t + phase) + offset.
struct TUNER_CORE_EXPORT ReferenceProfile {
  enum class Kind { step, sine };
  Kind kind = Kind::step;
  double amplitude = 1.0;  // m
  double omega = 0.0;      // rad/s (sine)
  double phase = 0.0;      // rad (sine)
  double offset = 0.0;     // m (sine; for a step, x_d before `start`)
  double start = 0.0;      // s (step)

  Reference at(double t) const;
};

// For a step: its size as the robot sees it, from x_d before the step (or the start, x = 0, when
// the step is at t = 0) to its final value; nullopt for a sine.
TUNER_CORE_EXPORT std::optional<double> step_size(const ReferenceProfile& reference);

struct TUNER_CORE_EXPORT Scenario {
  std::string name;
  std::string source = "built-in";  // where it came from, for error messages
  ReferenceProfile reference;
  // Plant parameters this scenario sets (payload, force pulse...), applied over the plant's
  // configuration; the controller's model never sees them.
  std::vector<std::pair<std::string, double>> plant_overrides;
  double duration = 10.0;   // s
  double dt = 1e-3;         // s
  State initial{};          // s(0)
  double theta_fall = 0.5;  // rad: |theta| >= this is a fall

  // Number of integration steps: duration / dt, rounded to the nearest integer.
  std::size_t steps() const;
};

// The three scenarios of the paper (docs/scenarios.md): step, sine, disturbance.
TUNER_CORE_EXPORT const std::vector<Scenario>& builtin_scenarios();

// A built-in scenario by name; throws UsageError listing the names that exist.
TUNER_CORE_EXPORT Scenario builtin_scenario(const std::string& name);

// Throws UsageError naming `where` if a field is out of range (dt, duration, fall angle...).
TUNER_CORE_EXPORT void validate(const Scenario& scenario, const std::string& where);

}  // namespace tuner
