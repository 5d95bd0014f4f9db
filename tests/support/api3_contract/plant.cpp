// COPY of the API 3 contract's Plant defaults (tests/support/api3_contract/README.md).
#include "tuner/plant.hpp"

namespace tuner {

Plant::~Plant() = default;

AffineModel Plant::affine(const State& s, double disturbance) const {
  const State at_zero = derivative(s, {0.0, disturbance});
  const State at_one = derivative(s, {1.0, disturbance});
  AffineModel m{at_zero, at_one};
  for (std::size_t i = 0; i < m.b.size(); ++i) m.b[i] = at_one[i] - at_zero[i];
  return m;
}

State Plant::step(const State& s, const PlantInput& in, double dt) const {
  return rk4_step([this](const State& x, const PlantInput& u) { return derivative(x, u); }, s, in,
                  dt);
}

}  // namespace tuner
