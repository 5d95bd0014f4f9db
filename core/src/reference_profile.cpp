#include "tuner/reference_profile.hpp"

#include <cmath>

namespace tuner {

std::optional<double> step_size(const ReferenceProfile& reference, double initial_output) {
  if (reference.kind != ReferenceProfile::Kind::step) return std::nullopt;
  const double before = reference.start > 0.0 ? reference.offset : initial_output;
  return reference.amplitude - before;
}

}  // namespace tuner
