#pragma once
// What a scenario asks of the plant's tracked output over time: a step or a sine.
#include <cmath>
#include <optional>

#include "tuner/export.hpp"
#include "tuner/state.hpp"

namespace tuner {

// The desired tracked output r(t), in its unit (PlantShape::states[tracked_state].unit). A step
// holds `amplitude` from `start` on (its rate 0: the jump itself is not differentiated); a sine
// is amplitude*sin(omega*t + phase) + offset.
struct TUNER_CORE_EXPORT ReferenceProfile {
  enum class Kind { step, sine };
  Kind kind = Kind::step;
  double amplitude = 1.0;
  double omega = 0.0;   // rad/s (sine)
  double phase = 0.0;   // rad (sine)
  double offset = 0.0;  // sine; for a step, r before `start`
  double start = 0.0;   // s (step)

  // Defined below, in this header: the episode loop asks for it every step.
  Reference at(double t) const;
};

inline Reference ReferenceProfile::at(double t) const {
  switch (kind) {
    case Kind::step:
      return {t >= start ? amplitude : offset, 0.0, 0.0};
    case Kind::sine: {
      const double a = omega * t + phase;
      return {amplitude * std::sin(a) + offset, amplitude * omega * std::cos(a),
              -amplitude * omega * omega * std::sin(a)};
    }
  }
  return {};
}

// For a step: its size as the plant sees it, from r before the step (or the tracked output's
// initial value when the step is at t = 0) to its final value; nullopt for a sine.
TUNER_CORE_EXPORT std::optional<double> step_size(const ReferenceProfile& reference,
                                                  double initial_output = 0.0);

}  // namespace tuner
