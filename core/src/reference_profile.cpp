#include "tuner/reference_profile.hpp"

#include <cmath>

namespace tuner {

Reference ReferenceProfile::at(double t) const {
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

std::optional<double> step_size(const ReferenceProfile& reference) {
  if (reference.kind != ReferenceProfile::Kind::step) return std::nullopt;
  const double before = reference.start > 0.0 ? reference.offset : 0.0;
  return reference.amplitude - before;
}

}  // namespace tuner
