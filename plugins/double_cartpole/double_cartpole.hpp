#pragma once
// The double-cartpole plant: a double inverted pendulum on a force-driven cart (Bogdanov 2004,
// docs/plant.md). The equations are in double_cartpole_model.hpp; model_plant.hpp makes them a
// plugin plant.
#include <span>

#include "double_cartpole_model.hpp"
#include "model_plant.hpp"

namespace tuner::double_cartpole {

struct DoubleCartpoleTraits {
  using Model = DoubleCartpoleModel;
  static constexpr const char* kName = "double-cartpole";
  // Name, default, accepted range, unit and description of every parameter, in order.
  static ParameterList parameters();
  static PlantShape shape();
  // From values in parameters() order, already checked.
  static Model model(std::span<const double> values);
  static plants::Pulse disturbance(std::span<const double> values);  // the push at the tip
  static double input_limit(std::span<const double> values);         // Fmax
};

using DoubleCartpolePlant = plants::PlantOf<DoubleCartpoleTraits>;
using DoubleCartpoleFactory = plants::ModelPlantFactory<DoubleCartpoleTraits>;

}  // namespace tuner::double_cartpole
