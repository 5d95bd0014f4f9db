// Out-of-line destructors: the key functions that give each interface one typeinfo, in the core
// library, shared by the engine and every plugin.
#include "tuner/controller.hpp"
#include "tuner/episode.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/plugin_base.hpp"

namespace tuner {

PluginFactory::~PluginFactory() = default;
Controller::~Controller() = default;
Optimizer::~Optimizer() = default;
TrajectorySink::~TrajectorySink() = default;
Evaluator::~Evaluator() = default;

void ControllerFactory::check_plant(const PlantShape& /*shape*/) const {}
ParameterList ControllerFactory::parameters_for(const PlantShape& /*shape*/) const {
  return parameters();
}
std::optional<ControllerLinearization> ControllerFactory::linearization(
    std::span<const double> /*gains*/, const ControllerSetup& /*setup*/) const {
  return std::nullopt;
}
ParameterList ControllerFactory::parameters_for_model(const Plant& model) const {
  return parameters_for(model.shape());
}

bool Optimizer::finished() const { return iteration() >= total_iterations(); }

}  // namespace tuner
