#pragma once
// Test doubles and the closed loop the controller tests run: Plant::step with zero-order hold,
// dt = 1 ms, the controller called at the start of every step (as the engine does).
#include <cmath>
#include <functional>
#include <numbers>

#include "tuner/controller.hpp"
#include "tuner/plant.hpp"
#include "../support/position_tilt.hpp"

namespace tuner::test {

// A single-axis plant with the tilt removed: x_dd = -damping x_dot + gain Va + push, theta and
// theta_dot identically 0 (so its affine form has b_theta = 0). `push` is a constant
// acceleration a model built with push = 0 does not know.
class SingleAxisPlant : public Plant {
 public:
  SingleAxisPlant(double damping, double gain, double push = 0.0)
      : damping_(damping), gain_(gain), push_(push) {}
  const PlantShape& shape() const override { return testing::shared_position_tilt_shape(); }
  State derivative(const State& s, const PlantInput& in) const override {
    return {s[kXDot], -damping_ * s[kXDot] + gain_ * in.u + push_, 0.0, 0.0};
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double v) const override { return v; }

 private:
  double damping_, gain_, push_;
};

inline constexpr double kThetaFall = 0.5;  // rad

inline Reference unit_step(double) { return {1.0, 0.0, 0.0}; }

// The paper's sine: x_d = 0.5 sin(pi t / 2).
inline Reference paper_sine(double t) {
  const double w = std::numbers::pi / 2.0;
  return {0.5 * std::sin(w * t), 0.5 * w * std::cos(w * t), -0.5 * w * w * std::sin(w * t)};
}

// Runs `steps` steps from `initial`, stopping early (as the engine does) at a fall: |theta| >=
// 0.5 rad or a non-finite state. After each controller call, `observe(k, t, s, va)` sees the state
// at t_k and the voltage held from t_k. Returns the last state (the fallen one on a fall).
inline State run_closed_loop(
    const Plant& plant, Controller& controller, const std::function<Reference(double)>& reference,
    long steps, double dt, State initial = State(4),
    const std::function<void(long, double, const State&, double)>& observe = {}) {
  State s = initial.empty() ? State(4) : initial;  // {}: at rest at the origin
  for (long k = 0; k < steps; ++k) {
    const double t = k * dt;
    const double va = controller.update(t, s, reference(t));
    if (observe) observe(k, t, s, va);
    s = plant.step(s, {plant.limit_input(va), plant.disturbance(t)}, dt);
    if (!(std::abs(s[kTheta]) < kThetaFall) || !std::isfinite(s[kX])) break;
  }
  return s;
}

}  // namespace tuner::test
