#pragma once
// Test-double plants with dynamics that have closed-form solutions.
#include <algorithm>
#include <cmath>
#include <limits>

#include "tuner/controller.hpp"
#include "tuner/plant.hpp"
#include "position_tilt.hpp"

namespace tuner::testing {

// x_dd = u; theta_dd = a * theta (a > 0: an unstable tilt that falls as theta0 cosh(sqrt(a) t)).
class DoubleIntegrator final : public Plant {
 public:
  explicit DoubleIntegrator(double a = 0.0, double vmax = 0.0, double nan_after = 1e300)
      : a_(a), vmax_(vmax), nan_after_x_(nan_after) {}
  const PlantShape& shape() const override { return shared_position_tilt_shape(); }
  State derivative(const State& s, const PlantInput& in) const override {
    if (s[kX] > nan_after_x_) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {nan, nan, nan, nan};
    }
    return {s[kXDot], in.u, s[kThetaDot], a_ * s[kTheta]};
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double v) const override {
    return vmax_ > 0.0 ? std::clamp(v, -vmax_, vmax_) : v;
  }

 private:
  double a_, vmax_, nan_after_x_;
};

// Va = a function of time, for open-loop tests.
template <class F>
class OpenLoop final : public Controller {
 public:
  explicit OpenLoop(F f) : f_(f) {}
  double update(double t, const State&, const Reference&) override { return f_(t); }

 private:
  F f_;
};

}  // namespace tuner::testing
