#pragma once
// Building twsb plants by parameter name, as a user would configure them.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "../support/position_tilt.hpp"
#include "tuner/parameter.hpp"
#include "twsb.hpp"

namespace tuner::twsb::testing {

// The defaults with some parameters overridden by name; throws what the plant throws.
inline TwsbPlant make_twsb(std::initializer_list<std::pair<std::string, double>> overrides = {}) {
  const ParameterList params = twsb_parameters();
  std::vector<double> values = default_values(params);
  for (const auto& [name, value] : overrides)
    values.at(find_parameter(params, name).value()) = value;
  return TwsbPlant(TwsbParameters::table().from_values(values));
}

}  // namespace tuner::twsb::testing
