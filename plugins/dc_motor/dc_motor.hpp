#pragma once
// The dc-motor plant: a permanent-magnet DC motor as a position servo, states shaft angle,
// speed and armature current (docs/plant.md). The equations are in dc_motor_model.hpp;
// model_plant.hpp makes them a plugin plant.
#include "dc_motor_model.hpp"
#include "model_plant.hpp"

namespace tuner::dc_motor {

// The plant's parameters: the motor's constants, the load torque (T_load, T_start,
// T_duration), the voltage limit Vmax and the overcurrent trip I_trip.
struct DcMotorParameters : plants::ModelParameters<MotorConstants> {
  DcMotorParameters() {
    input_limit = 24.0;     // Vmax (V)
    terminal_limit = 20.0;  // I_trip (A)
  }
};

struct DcMotorTraits {
  using Model = DcMotorModel;
  using Parameters = DcMotorParameters;
  static constexpr const char* kName = "dc-motor";
  // Its lanes pay: 1.64 times the scalar path per candidate-step (docs/benchmarks.md).
  static constexpr bool kOffersLanes = true;
  // Name, member, accepted range, unit and description of every parameter, in order.
  static const OptionTable<Parameters>& table();
  static PlantShape shape();
};

using DcMotorPlant = plants::PlantOf<DcMotorTraits>;
using DcMotorFactory = plants::ModelPlantFactory<DcMotorTraits>;

}  // namespace tuner::dc_motor
