#include "ismc.hpp"

#include "tuner/error.hpp"
#include "tuner/sliding_mode_lanes.hpp"
#include "tuner/sliding_mode_linearization.hpp"

namespace tuner::ismc {

IsmcController::IsmcController(const IntegralSlidingModeOptions& options, const Plant& model)
    : law_(options), model_(&model) {}

double IsmcController::update(double /*t*/, const State& s, const Reference& ref) {
  return law_.update_ismc_voltage(s, ref, model_->affine(s, 0.0));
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

std::optional<ControllerLinearization> IsmcFactory::linearization(
    std::span<const double> gains, const ControllerSetup& setup) const {
  check_values(ismc_parameters(), gains, "ismc");
  if (setup.model == nullptr) throw UsageError("ismc: needs a model plant (none was given)");
  return sliding_mode_linearization(
      sliding_mode_options(gains, setup.dt, position_tilt_indices(setup, "ismc")), *setup.model);
}

namespace {

// ISMC for a lane group: the law per lane on the model's affine form per lane.
class IsmcLanes final : public ControllerLanes {
 public:
  IsmcLanes(const ControllerSetup& setup, const PlantLanes& model)
      : dt_(setup.dt),
        indices_(position_tilt_indices(setup, "ismc")),
        law_(sliding_mode_options(default_values(ismc_parameters()), dt_, indices_)),
        model_(&model),
        affine_{LaneState(setup.model->shape().size()), LaneState(setup.model->shape().size())} {}

  void set_gains(std::size_t lane, std::span<const double> gains) override {
    check_values(ismc_parameters(), gains, "ismc");
    law_.set_lane(lane, sliding_mode_options(gains, dt_, indices_));
  }
  void update(const LaneValues& /*t*/, const LaneState& s, const LaneReference& ref,
              const LaneMask& active, LaneValues& u) override {
    model_->affine(s, no_disturbance_, affine_);  // the model knows no disturbance
    law_.update(s, ref, affine_, active);
    u = law_.ismc_voltage();
  }

 private:
  double dt_;
  PositionTiltIndices indices_;
  IntegralSlidingModeLanes law_;
  const PlantLanes* model_;
  LaneAffineModel affine_;
  const LaneValues no_disturbance_{};
};

}  // namespace

std::unique_ptr<ControllerLanes> IsmcFactory::create_lanes(const ControllerSetup& setup) const {
  if (setup.model == nullptr || setup.model->lanes() == nullptr) return nullptr;
  return std::make_unique<IsmcLanes>(setup, *setup.model->lanes());
}

}  // namespace tuner::ismc
