#include "state_feedback.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "tuner/error.hpp"
#include "tuner/state_feedback_lanes.hpp"

namespace tuner::state_feedback {

namespace {

ParameterList twsb_gains() {
  // The nominal LQR gain (lqr defaults) is K = [-31.6, -40.3, -257.9, -32.3]; Va > 0 drives
  // toward +x, so a robot behind its target (x < x_d) first gets a positive voltage.
  return {
      {"k_x", -32.0, -3000.0, 1000.0, "V/m", "gain on the position error x - x_d"},
      {"k_x_dot", -40.0, -2300.0, 700.0, "V s/m", "gain on the velocity error x_dot - x_d_dot"},
      {"k_theta", -258.0, -12000.0, 3700.0, "V/rad", "gain on the tilt theta"},
      {"k_theta_dot", -32.0, -1400.0, 400.0, "V s/rad", "gain on the tilt rate theta_dot"},
  };
}

std::string gain_unit(const Quantity& input, const Quantity& state) {
  if (state.unit.empty()) return input.unit;
  return (input.unit.empty() ? "1" : input.unit) + "/(" + state.unit + ")";
}

// Names, units and descriptions; defaults and boxes 0 until derived.
ParameterList gain_layout(const PlantShape& shape) {
  ParameterList list;
  for (const Quantity& q : shape.states)
    list.push_back({"k_" + q.name, 0.0, 0.0, 0.0, gain_unit(shape.input, q),
                    "gain on the error of " + q.name});
  return list;
}

bool is_twsb_layout(const ParameterList& layout) {
  return parameter_names(layout) == parameter_names(twsb_gains());
}

// Whether the list's default gains stabilize the linearization: the twsb values are kept only
// for a plant they were picked for (another plant may reuse twsb's state names).
bool stabilizes(const LinearModel& lin, const ParameterList& gains) {
  const std::vector<double> k = default_values(gains);
  const Eigen::Map<const Eigen::RowVectorXd> K(k.data(), static_cast<Eigen::Index>(k.size()));
  return spectral_abscissa(lin.A - lin.B * K) < 0.0;
}

}  // namespace

ParameterList state_feedback_parameters(const PlantShape& shape, const LinearModel& lin) {
  ParameterList list = gain_layout(shape);
  if (is_twsb_layout(list) && stabilizes(lin, twsb_gains())) return twsb_gains();
  require_stabilizable(lin, shape, "state-feedback");
  State unit_weights(list.size());
  for (double& q : unit_weights) q = 1.0;
  const State K = diagonal_lqr_gain(lin, unit_weights, 1.0);
  for (std::size_t i = 0; i < list.size(); ++i) {
    list[i].default_value = K[i];
    // A gain the LQR leaves at 0 still gets a box: [-1, 1] in its own units.
    list[i].lower = K[i] == 0.0 ? -1.0 : std::min(-K[i], 10.0 * K[i]);
    list[i].upper = K[i] == 0.0 ? 1.0 : std::max(-K[i], 10.0 * K[i]);
  }
  return list;
}

ParameterList StateFeedbackFactory::parameters() const { return twsb_gains(); }

ParameterList StateFeedbackFactory::parameters_for(const PlantShape& shape) const {
  const ParameterList layout = gain_layout(shape);
  if (is_twsb_layout(layout)) return twsb_gains();
  throw RunError(
      "state-feedback: the default gains of a plant other than twsb come from its model "
      "(ControllerFactory::parameters_for_model)");
}

ParameterList StateFeedbackFactory::parameters_for_model(const Plant& model) const {
  return state_feedback_parameters(model.shape(), operating_point_linearization(model));
}

namespace {

// The law of one candidate's gains for the model's shape and linearization.
StateFeedbackLaw law_for(std::span<const double> gains, const PlantShape& shape,
                         const LinearModel& lin) {
  check_values(gain_layout(shape), gains, "state-feedback");
  State K(gains.size());
  for (std::size_t i = 0; i < gains.size(); ++i) K[i] = gains[i];
  return make_state_feedback_law(shape, lin, K);
}

}  // namespace

std::unique_ptr<Controller> StateFeedbackFactory::create(std::span<const double> gains,
                                                         const ControllerSetup& setup) const {
  if (setup.model == nullptr) throw UsageError("state-feedback: needs a model plant");
  return std::make_unique<StateFeedbackController>(
      law_for(gains, setup.model->shape(), operating_point_linearization(*setup.model)));
}

std::optional<ControllerLinearization> StateFeedbackFactory::linearization(
    std::span<const double> gains, const ControllerSetup& setup) const {
  if (setup.model == nullptr) throw UsageError("state-feedback: needs a model plant");
  const PlantShape& shape = setup.model->shape();
  return ControllerLinearization::static_gain(
      law_for(gains, shape, operating_point_linearization(*setup.model)).gain);
}

std::unique_ptr<ControllerLanes> StateFeedbackFactory::create_lanes(
    const ControllerSetup& setup) const {
  if (setup.model == nullptr) return nullptr;  // create() says why, per candidate
  const PlantShape& shape = setup.model->shape();
  return std::make_unique<StateFeedbackLanes>(
      [&shape, lin = operating_point_linearization(*setup.model)](std::span<const double> gains) {
        return law_for(gains, shape, lin);
      });
}

}  // namespace tuner::state_feedback
