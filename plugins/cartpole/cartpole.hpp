#pragma once
// The cartpole plant: a pole on a cart driven by a DC motor through a pulley (docs/plant.md).
// The equations are in cartpole_model.hpp; model_plant.hpp makes them a plugin plant.
#include "cartpole_model.hpp"
#include "model_plant.hpp"

namespace tuner::cartpole {

// The plant's parameters: the model's constants, the push at the pole's tip (F, F_start,
// F_duration), the voltage limit Vmax and the fall angle theta_fall.
struct CartpoleParameters : plants::ModelParameters<CartpoleConstants> {
  CartpoleParameters() {
    input_limit = 12.0;    // Vmax (V)
    terminal_limit = 0.5;  // theta_fall (rad)
  }
};

struct CartpoleTraits {
  using Model = CartpoleModel;
  using Parameters = CartpoleParameters;
  static constexpr const char* kName = "cartpole";
  // Its lanes pay: 1.32-1.55 times the scalar path per candidate-step (docs/benchmarks.md).
  static constexpr bool kOffersLanes = true;
  // Name, member, accepted range, unit and description of every parameter, in order.
  static const OptionTable<Parameters>& table();
  static PlantShape shape();
};

using CartpolePlant = plants::PlantOf<CartpoleTraits>;
using CartpoleFactory = plants::ModelPlantFactory<CartpoleTraits>;

}  // namespace tuner::cartpole
