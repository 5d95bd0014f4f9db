#pragma once
// Full state feedback u = u0 - K (s - s_ref) with K given, one gain per state, for any plant
// (s_ref: the operating point with the reference on the tracked state; tuner/linear_model.hpp).
#include <memory>
#include <span>

#include "tuner/controller.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/parameter.hpp"

namespace tuner::state_feedback {

// The gains' parameters, k_<state name> per state, given the model's operating-point
// linearization. The twsb layout (state names x, x_dot, theta, theta_dot) keeps its hand-picked
// defaults and boxes (those of parameters()) where their default stabilizes the linearization
// (another plant may use the same names). Any other plant gets the derived rule of
// docs/controllers.md: the default is the LQR gain for unit weights (Q = I, R = 1), the box runs
// from -1 to 10 times it (the default's sign on the long side, through 0 to the other sign).
// Throws UsageError if the linearization is not stabilizable (no default gain exists).
ParameterList state_feedback_parameters(const PlantShape& shape, const LinearModel& lin);

class StateFeedbackFactory : public ControllerFactory {
 public:
  // The twsb list k_x, k_x_dot, k_theta, k_theta_dot: its nominal LQR gain for the lqr plugin's
  // twsb defaults, rounded (stabilizing); the box contains it with wide margins and both signs
  // for every gain.
  ParameterList parameters() const override;
  // The twsb list for the twsb layout; for any other plant the names, units and descriptions,
  // and a RunError: its defaults come from the model (parameters_for_model).
  ParameterList parameters_for(const PlantShape& shape) const override;
  ParameterList parameters_for_model(const Plant& model) const override;
  // u = u0 - K (s - s_ref): the static gain K itself.
  std::optional<ControllerLinearization> linearization(std::span<const double> gains,
                                                       const ControllerSetup& setup) const override;
  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override;
  // The same law over lanes (tuner/state_feedback_lanes.hpp); nullptr without a model plant.
  std::unique_ptr<ControllerLanes> create_lanes(const ControllerSetup& setup) const override;
};

}  // namespace tuner::state_feedback
