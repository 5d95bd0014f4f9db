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

State Plant::step(const State& s, const PlantInput& in, double dt) const {
  return rk4_step([this](const State& x, const PlantInput& u) { return derivative(x, u); }, s, in,
                  dt);
}

}  // namespace tuner
