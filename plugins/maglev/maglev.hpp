#pragma once
// The maglev plant: a steel ball held below an electromagnet, states gap, its rate and coil
// current (docs/plant.md). It does not rest at zero: its operating point is z0 = 10 mm at
// i0 = 1 A, V0 = 10 V. The equations are in maglev_model.hpp; model_plant.hpp makes them a plugin
// plant.
#include "maglev_model.hpp"
#include "model_plant.hpp"

namespace tuner::maglev {

// The plant's parameters: the constants, a vertical force pulse on the ball (F, F_start,
// F_duration), the voltage limit Vmax and the two ends of its terminal windows.
struct MaglevParameters : plants::ModelParameters<MaglevConstants> {
  double z_min = 0.002;                       // the ball hits the magnet at z <= this (m)
  double z_max = 0.03;                        // and drops out of the field at z >= this (m)
  MaglevParameters() { input_limit = 30.0; }  // Vmax (V)
};

struct MaglevTraits {
  using Model = MaglevModel;
  using Parameters = MaglevParameters;
  static constexpr const char* kName = "maglev";
  // Its lanes pay: 1.49-1.53 times the scalar path per candidate-step (docs/benchmarks.md).
  static constexpr bool kOffersLanes = true;
  // Name, member, accepted range, unit and description of every parameter, in order.
  static const OptionTable<Parameters>& table();
  static PlantShape shape();
};

using MaglevPlant = plants::PlantOf<MaglevTraits>;
using MaglevFactory = plants::ModelPlantFactory<MaglevTraits>;

}  // namespace tuner::maglev
