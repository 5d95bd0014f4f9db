#include <cmath>

#include "tuner/format.hpp"
#include "tuner/swarm/bounds.hpp"
#include "tuner/swarm/options.hpp"

namespace tuner::swarm {

bool values_in_range(const ParameterList& specs, std::span<const double> values,
                     std::string* error) {
  for (std::size_t i = 0; i < specs.size() && i < values.size(); ++i) {
    if (values[i] >= specs[i].lower && values[i] <= specs[i].upper) continue;
    if (error)
      *error = specs[i].name + " = " + format_number(values[i]) + " is outside [" +
               format_number(specs[i].lower) + ", " + format_number(specs[i].upper) + "]";
    return false;
  }
  return true;
}

bool value_is_integer(const ParameterList& specs, std::span<const double> values, std::size_t index,
                      std::string* error) {
  if (values[index] == std::round(values[index])) return true;
  if (error)
    *error = specs[index].name + " = " + format_number(values[index]) + " must be an integer";
  return false;
}

void check_setup(const OptimizerSetup& setup, std::string_view optimizer) {
  const std::string where(optimizer);
  if (setup.population < 2)
    throw UsageError(where + ": population " + std::to_string(setup.population) +
                     " is too small (at least 2)");
  if (setup.iterations < 1)
    throw UsageError(where + ": iterations must be at least 1, got " +
                     std::to_string(setup.iterations));
  check_box(setup.box, optimizer);
}

}  // namespace tuner::swarm
