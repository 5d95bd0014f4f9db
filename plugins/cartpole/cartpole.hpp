#pragma once
// The cartpole plant: a pole on a cart driven by a DC motor through a pulley (docs/plant.md).
// The equations are in cartpole_model.hpp; model_plant.hpp makes them a plugin plant.
#include <span>

#include "cartpole_model.hpp"
#include "model_plant.hpp"

namespace tuner::cartpole {

struct CartpoleTraits {
  using Model = CartpoleModel;
  static constexpr const char* kName = "cartpole";
  // Name, default, accepted range, unit and description of every parameter, in order.
  static ParameterList parameters();
  static PlantShape shape();
  // From values in parameters() order, already checked.
  static Model model(std::span<const double> values);
  static plants::Pulse disturbance(std::span<const double> values);  // the push at the tip
  static double input_limit(std::span<const double> values);         // Vmax
};

using CartpolePlant = plants::PlantOf<CartpoleTraits>;
using CartpoleFactory = plants::ModelPlantFactory<CartpoleTraits>;

}  // namespace tuner::cartpole
