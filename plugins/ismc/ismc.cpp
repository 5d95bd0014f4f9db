#include "ismc.hpp"

#include "tuner/error.hpp"

namespace tuner::ismc {

IsmcController::IsmcController(const IntegralSlidingModeOptions& options, const Plant& model)
    : law_(options), model_(&model) {}

double IsmcController::update(double /*t*/, const State& s, const Reference& ref) {
  law_.update(s, ref, model_->affine(s, 0.0));
  return law_.ismc_voltage();
}

ParameterList ismc_parameters() { return sliding_mode_parameters(); }

void IsmcFactory::check_plant(const PlantShape& shape) const {
  require_position_tilt(shape, "ismc");
}

ParameterList IsmcFactory::parameters() const { return ismc_parameters(); }

std::unique_ptr<Controller> IsmcFactory::create(std::span<const double> gains,
                                                const ControllerSetup& setup) const {
  check_values(ismc_parameters(), gains, "ismc");
  if (setup.model == nullptr) throw UsageError("ismc: needs a model plant (none was given)");
  return std::make_unique<IsmcController>(
      sliding_mode_options(gains, setup.dt, position_tilt_indices(setup, "ismc")), *setup.model);
}

}  // namespace tuner::ismc
