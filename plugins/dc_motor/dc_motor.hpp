#pragma once
// The dc-motor plant: a permanent-magnet DC motor as a position servo, states shaft angle,
// speed and armature current (docs/plant.md). The equations are in dc_motor_model.hpp;
// model_plant.hpp makes them a plugin plant.
#include <span>

#include "dc_motor_model.hpp"
#include "model_plant.hpp"

namespace tuner::dc_motor {

struct DcMotorTraits {
  using Model = DcMotorModel;
  static constexpr const char* kName = "dc-motor";
  // Name, default, accepted range, unit and description of every parameter, in order.
  static ParameterList parameters();
  static PlantShape shape();
  // From values in parameters() order, already checked.
  static Model model(std::span<const double> values);
  static plants::Pulse disturbance(std::span<const double> values);  // the load torque
  static double input_limit(std::span<const double> values);         // Vmax
};

using DcMotorPlant = plants::PlantOf<DcMotorTraits>;
using DcMotorFactory = plants::ModelPlantFactory<DcMotorTraits>;

}  // namespace tuner::dc_motor
