#pragma once
// LQR: state feedback with K from the model plant's linearization at the upright and the
// continuous algebraic Riccati equation, for the weights Q = diag(q_x, q_x_dot, q_theta,
// q_theta_dot) and R = r.
#include <memory>
#include <span>
#include <string>

#include "tuner/controller.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"

namespace tuner::lqr {

struct LqrWeights {
  double q_x = 100.0;
  double q_x_dot = 10.0;
  double q_theta = 1.0;
  double q_theta_dot = 1.0;
  double r = 0.1;

  // In parameters() order.
  static LqrWeights from_values(std::span<const double> values);
  // Throws UsageError naming the first weight that is not positive.
  void validate(const std::string& where) const;
};

// The LQR gain of `model` linearized at the upright with zero voltage. Throws UsageError for bad
// weights, RunError if the Riccati equation has no stabilizing solution.
StateGain upright_lqr_gain(const Plant& model, const LqrWeights& weights);

class LqrFactory : public ControllerFactory {
 public:
  ParameterList parameters() const override;
  // Computes the gain once, from setup.model.
  std::unique_ptr<Controller> create(std::span<const double> weights,
                                     const ControllerSetup& setup) const override;
};

}  // namespace tuner::lqr
