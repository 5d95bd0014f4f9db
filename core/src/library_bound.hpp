#pragma once
// Factories and objects that keep a plugin's library loaded for as long as they live.
//
// A plugin's factory is wrapped once by the registry; every plant, controller and optimizer it
// makes comes back wrapped too, holding the plugin's factory (and through it the library). So
// whichever object is destroyed last, the plugin's code is still mapped when its destructor runs
// (docs/design.md, plugins). The cost is one forwarding call per use.
#include <memory>

#include "tuner/controller.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/plant.hpp"

namespace tuner::detail {

std::shared_ptr<const PlantFactory> bind_library(std::shared_ptr<const PlantFactory> inner);
std::shared_ptr<const ControllerFactory> bind_library(
    std::shared_ptr<const ControllerFactory> inner);
std::shared_ptr<const OptimizerFactory> bind_library(std::shared_ptr<const OptimizerFactory> inner);

}  // namespace tuner::detail
