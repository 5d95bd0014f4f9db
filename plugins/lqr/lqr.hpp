#pragma once
// LQR: state feedback u = u0 - K (s - s_ref) with K from the model plant's linearization at its
// operating point (PlantShape::operating_point, operating_input) and the continuous algebraic
// Riccati equation, for the weights Q = diag(q_<state> ...) and R = r. Works for any plant.
#include <memory>
#include <span>
#include <string>

#include "tuner/controller.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"

namespace tuner::lqr {

// Q's diagonal (one weight per state, in state order) and R.
struct LqrWeights {
  State q;
  double r = 1.0;

  // In parameters_for() order: the n q weights, then r. Throws UsageError naming the first
  // weight that is not positive or a wrong count.
  static LqrWeights from_values(std::span<const double> values, const PlantShape& shape);
};

// The weights' parameters for a plant: q_<state name> per state and r, log scale. The twsb
// layout (state names x, x_dot, theta, theta_dot) keeps its hand-picked defaults and boxes (those
// of parameters()); any other plant gets the derived rule of docs/controllers.md: every weight 1
// (in the squared inverse units of its state or input), its box [1e-3, 1e3].
ParameterList lqr_parameters(const PlantShape& shape);

// The LQR gain for a plant's operating-point linearization `lin`. Throws UsageError if it is not
// stabilizable (require_stabilizable) and RunError if the Riccati equation has no accurate
// stabilizing solution.
State operating_point_lqr_gain(const LinearModel& lin, const PlantShape& shape,
                               const LqrWeights& weights);

class LqrFactory : public ControllerFactory {
 public:
  // The twsb list (q_x, q_x_dot, q_theta, q_theta_dot, r): what `tuner plugins` lists.
  ParameterList parameters() const override;
  ParameterList parameters_for(const PlantShape& shape) const override;
  // parameters_for(model.shape()), after checking once, at start, that the model's
  // linearization is stabilizable (otherwise a UsageError of one line, not a failure per episode).
  ParameterList parameters_for_model(const Plant& model) const override;
  // Computes the gain once per episode, from setup.model.
  std::unique_ptr<Controller> create(std::span<const double> weights,
                                     const ControllerSetup& setup) const override;
  // The static gain K of u = u0 - K (s - s_ref), the one create() applies.
  std::optional<ControllerLinearization> linearization(std::span<const double> weights,
                                                       const ControllerSetup& setup) const override;
  // The same over lanes (tuner/state_feedback_lanes.hpp), a gain per lane from its weights;
  // nullptr without a model plant.
  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override;
};

}  // namespace tuner::lqr
