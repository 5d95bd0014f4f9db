#include "adaline.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::mismc {

bool AdalineOptions::is_valid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(learning_rate >= 0.0) || !std::isfinite(learning_rate))
    return fail("gamma = " + format_number(learning_rate) + ": the learning rate must be >= 0");
  if (!(weight_limit > 0.0) || !std::isfinite(weight_limit))
    return fail("weight_limit = " + format_number(weight_limit) + " must be > 0");
  for (double w : initial_weights)
    if (!(std::abs(w) <= weight_limit))
      return fail("initial weight " + format_number(w) + " is outside +-weight_limit");
  return true;
}

Adaline::Adaline(const AdalineOptions& options)
    : options_(options), weights_(options.initial_weights) {
  std::string why;
  if (!options_.is_valid(&why)) throw UsageError("adaline: " + why);
}

}  // namespace tuner::mismc
