#pragma once
// The double-cartpole plant: a double inverted pendulum on a force-driven cart (Bogdanov 2004,
// docs/plant.md). The equations are in double_cartpole_model.hpp; model_plant.hpp makes them a
// plugin plant.
#include "double_cartpole_model.hpp"
#include "model_plant.hpp"

namespace tuner::double_cartpole {

// The plant's parameters: the model's constants, the push at the upper tip (F, F_start,
// F_duration), the force limit Fmax and the fall angle theta_fall.
struct DoubleCartpoleParameters : plants::ModelParameters<DoubleCartpoleConstants> {
  DoubleCartpoleParameters() {
    input_limit = 0.0;     // Fmax (N): no limit
    terminal_limit = 0.5;  // theta_fall (rad)
  }
};

struct DoubleCartpoleTraits {
  using Model = DoubleCartpoleModel;
  using Parameters = DoubleCartpoleParameters;
  static constexpr const char* kName = "double-cartpole";
  // No lanes: three sines and cosines per derivative dominate, which the plain-loop lanes
  // compute one lane at a time as the scalar path does; with its idle lanes it ran 0.88-0.95
  // times the scalar path (docs/benchmarks.md).
  static constexpr bool kOffersLanes = false;
  // Name, member, accepted range, unit and description of every parameter, in order.
  static const OptionTable<Parameters>& table();
  static PlantShape shape();
};

using DoubleCartpolePlant = plants::PlantOf<DoubleCartpoleTraits>;
using DoubleCartpoleFactory = plants::ModelPlantFactory<DoubleCartpoleTraits>;

}  // namespace tuner::double_cartpole
