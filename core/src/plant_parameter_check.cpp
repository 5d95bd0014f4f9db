#include "plant_parameter_check.hpp"

#include "tuner/error.hpp"

namespace tuner::detail {

void check_plant_parameters(const PlantShape& shape, const ParameterList& params,
                            const std::string& where) {
  const auto must_exist = [&](const std::string& role, const std::string& name) {
    if (!name.empty() && !find_parameter(params, name))
      throw UsageError(where + ": its " + role + " '" + name + "' is not a parameter of the plant" +
                       " (plant: " + parameter_names(params) + ")");
  };
  must_exist("input limit parameter", shape.input_limit_parameter);
  if (shape.terminal) must_exist("terminal parameter", shape.terminal->limit_parameter);
  // A window's bound is a parameter's name, or its negative with a leading '-'.
  const auto bound_name = [](const std::string& bound) {
    return bound.starts_with('-') ? bound.substr(1) : bound;
  };
  for (const TerminalWindow& w : shape.terminal_windows) {
    must_exist("terminal window '" + w.what + "' lower bound", bound_name(w.lower_parameter));
    must_exist("terminal window '" + w.what + "' upper bound", bound_name(w.upper_parameter));
  }
  for (const Quantity& q : shape.states)
    if (find_parameter(params, q.name + "0"))
      throw UsageError(where + ": the parameter '" + q.name + "0' has the name of state " + q.name +
                       "'s initial-state key (" + q.name +
                       "0 in --set and scenario settings); rename the parameter");
}

}  // namespace tuner::detail
