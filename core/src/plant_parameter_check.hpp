#pragma once
// What a plant's shape says about its parameters, checked against parameters() once when the
// factory's shape is read (plugin_boundary.cpp), so a plugin whose shape and parameters disagree
// is refused at load instead of running with a limit or terminal value that does not exist.
#include <string>

#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"

namespace tuner::detail {

// Throws UsageError naming `where` and both names when the shape's input-limit or terminal
// parameter is not one of `params`, or when a parameter takes the name of a state's initial-state
// key (state x: x0), which a --set or a scenario setting would give to the initial state.
void check_plant_parameters(const PlantShape& shape, const ParameterList& params,
                            const std::string& where);

}  // namespace tuner::detail
