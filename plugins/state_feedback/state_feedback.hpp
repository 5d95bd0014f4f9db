#pragma once
// Full state feedback Va = -K (s - s_ref), s_ref = [x_d, x_d_dot, 0, 0], with K given.
#include <memory>
#include <span>

#include "tuner/controller.hpp"
#include "tuner/parameter.hpp"

namespace tuner::state_feedback {

class StateFeedbackFactory : public ControllerFactory {
 public:
  // k_x, k_x_dot, k_theta, k_theta_dot. The defaults are the nominal robot's LQR gain for the
  // lqr plugin's default weights, rounded (stabilizing); the box contains it with wide margins
  // and both signs for every gain.
  ParameterList parameters() const override;
  std::unique_ptr<Controller> create(std::span<const double> gains,
                                     const ControllerSetup& setup) const override;
};

}  // namespace tuner::state_feedback
