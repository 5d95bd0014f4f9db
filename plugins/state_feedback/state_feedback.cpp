#include "state_feedback.hpp"

#include "tuner/error.hpp"
#include "tuner/linear_model.hpp"

namespace tuner::state_feedback {

ParameterList StateFeedbackFactory::parameters() const {
  // The nominal LQR gain (lqr defaults) is K = [-31.6, -40.3, -257.9, -32.3]; Va > 0 drives
  // toward +x, so a robot behind its target (x < x_d) first gets a positive voltage.
  return {
      {"k_x", -32.0, -3000.0, 1000.0, "V/m", "gain on the position error x - x_d"},
      {"k_x_dot", -40.0, -2300.0, 700.0, "V s/m", "gain on the velocity error x_dot - x_d_dot"},
      {"k_theta", -258.0, -12000.0, 3700.0, "V/rad", "gain on the tilt theta"},
      {"k_theta_dot", -32.0, -1400.0, 400.0, "V s/rad", "gain on the tilt rate theta_dot"},
  };
}

std::unique_ptr<Controller> StateFeedbackFactory::create(std::span<const double> gains,
                                                         const ControllerSetup& setup) const {
  check_values(parameters(), gains, "state-feedback");
  const PlantShape* shape = plant_shape(setup);
  if (shape == nullptr) throw UsageError("state-feedback: needs the plant's shape (none was given)");
  return std::make_unique<StateFeedbackController>(
      StateGain{gains[0], gains[1], gains[2], gains[3]}, *shape);
}

}  // namespace tuner::state_feedback
