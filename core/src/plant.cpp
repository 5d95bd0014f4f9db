#include "tuner/plant.hpp"

namespace tuner {

Plant::~Plant() = default;

AffineModel Plant::affine(const State& s, double force) const {
  const State at_zero = derivative(s, {0.0, force});
  const State at_one = derivative(s, {1.0, force});
  AffineModel m;
  m.f = {at_zero[kXDot], at_zero[kThetaDot]};
  m.b = {at_one[kXDot] - at_zero[kXDot], at_one[kThetaDot] - at_zero[kThetaDot]};
  return m;
}

namespace {
State axpy(const State& s, double h, const State& k) {
  State r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = s[i] + h * k[i];
  return r;
}
}  // namespace

State Plant::step(const State& s, const PlantInput& in, double dt) const {
  const State k1 = derivative(s, in);
  const State k2 = derivative(axpy(s, 0.5 * dt, k1), in);
  const State k3 = derivative(axpy(s, 0.5 * dt, k2), in);
  const State k4 = derivative(axpy(s, dt, k3), in);
  State next;
  for (std::size_t i = 0; i < next.size(); ++i)
    next[i] = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

}  // namespace tuner
