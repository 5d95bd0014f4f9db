#include "lqr.hpp"

#include <Eigen/Core>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::lqr {

LqrWeights LqrWeights::from_values(std::span<const double> v) {
  return {v[0], v[1], v[2], v[3], v[4]};
}

void LqrWeights::validate(const std::string& where) const {
  const std::pair<const char*, double> weights[] = {{"q_x", q_x},
                                                    {"q_x_dot", q_x_dot},
                                                    {"q_theta", q_theta},
                                                    {"q_theta_dot", q_theta_dot},
                                                    {"r", r}};
  for (const auto& [name, value] : weights)
    if (!(value > 0.0))
      throw UsageError(where + ": " + name + " = " + format_number(value) + " must be positive");
}

StateGain upright_lqr_gain(const Plant& model, const LqrWeights& weights) {
  weights.validate("lqr");
  const PlantShape& shape = model.shape();
  const LinearModel lin = linearize(model, shape.operating_point, shape.operating_input);
  const Eigen::Matrix4d Q =
      Eigen::Vector4d(weights.q_x, weights.q_x_dot, weights.q_theta, weights.q_theta_dot)
          .asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, weights.r);
  const Eigen::MatrixXd K = lqr_gain(lin.A, lin.B, Q, R);
  return {K(0, 0), K(0, 1), K(0, 2), K(0, 3)};
}

ParameterList LqrFactory::parameters() const {
  // Only ratios matter (scaling Q and R together leaves K unchanged); the box spans four decades
  // around the defaults, searched on a log scale (each decade as likely), which give a 1 m step
  // a 4.1 s settling time, a 32 V peak, 0.17 rad tilt.
  const LqrWeights d;
  return {
      {"q_x", d.q_x, 0.1, 1e4, "1/m^2", "weight on the position error", ParameterScale::log},
      {"q_x_dot", d.q_x_dot, 1e-3, 1e3, "s^2/m^2", "weight on the velocity error",
       ParameterScale::log},
      {"q_theta", d.q_theta, 1e-3, 1e3, "1/rad^2", "weight on the tilt", ParameterScale::log},
      {"q_theta_dot", d.q_theta_dot, 1e-3, 1e3, "s^2/rad^2", "weight on the tilt rate",
       ParameterScale::log},
      {"r", d.r, 1e-3, 10.0, "1/V^2", "weight on the voltage", ParameterScale::log},
  };
}

std::unique_ptr<Controller> LqrFactory::create(std::span<const double> weights,
                                               const ControllerSetup& setup) const {
  check_values(parameters(), weights, "lqr");
  if (setup.model == nullptr) throw UsageError("lqr: needs a model plant to linearize");
  return std::make_unique<StateFeedbackController>(
      upright_lqr_gain(*setup.model, LqrWeights::from_values(weights)), *plant_shape(setup));
}

}  // namespace tuner::lqr
