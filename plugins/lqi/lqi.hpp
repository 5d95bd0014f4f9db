#pragma once
// LQI: LQR with integral action. The model's operating-point linearization is augmented with the
// integral of the tracking error, w' = y - r (y the tracked state), and the Riccati equation is
// solved for Q = diag(q_<state> ..., q_integral), R = r. The law is
//   u = u_ref - K (s - s_ref) - k_w w
// with (s_ref, u_ref) the model's steady state for r (StateFeedbackLaw, tuner/linear_model.hpp),
// so a set-point change needs no integral, and the integral removes what the model does not
// know: a constant disturbance (maglev's or dc-motor's `load` scenario) or a model error.
#include <memory>
#include <span>

#include "tuner/controller.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/parameter.hpp"

namespace tuner::lqi {

// lqr's weights (lqr::lqr_parameters) and q_integral, the weight on the error's integral.
ParameterList lqi_parameters(const PlantShape& shape);

// The law and the gain on the integral for one candidate's weights. Throws UsageError for
// weights lqr refuses, RunError if the augmented Riccati equation has no stabilizing solution
// (a plant whose tracked output has a zero at s = 0 cannot be integrated to a set point).
struct LqiLaw {
  StateFeedbackLaw law;
  double integral_gain = 0.0;
};
LqiLaw lqi_law(std::span<const double> weights, const PlantShape& shape, const LinearModel& lin);

class LqiFactory : public ControllerFactory {
 public:
  // The twsb list: lqr's twsb weights and q_integral.
  ParameterList parameters() const override;
  ParameterList parameters_for(const PlantShape& shape) const override;
  ParameterList parameters_for_model(const Plant& model) const override;
  std::unique_ptr<Controller> create(std::span<const double> weights,
                                     const ControllerSetup& setup) const override;
};

}  // namespace tuner::lqi
