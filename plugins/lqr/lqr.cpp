#include "lqr.hpp"

#include <Eigen/Core>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/option_table.hpp"
#include "tuner/state_feedback_lanes.hpp"

namespace tuner::lqr {

namespace {

// The hand-picked twsb weights. Only ratios matter (scaling Q and R together leaves K unchanged);
// the box spans four decades around the defaults, searched on a log scale (each decade as
// likely), which give a 1 m step a 4.1 s settling time, a 32 V peak, 0.17 rad tilt.
struct TwsbWeights {
  double q_x = 100.0, q_x_dot = 10.0, q_theta = 1.0, q_theta_dot = 1.0, r = 0.1;
  static const OptionTable<TwsbWeights>& table() {
    using W = TwsbWeights;
    constexpr auto log = ParameterScale::log;
    constexpr auto real = OptionKind::real;
    static const OptionTable<W> t{{
        {"q_x", &W::q_x, 0.1, 1e4, "1/m^2", "weight on the position error", real, log},
        {"q_x_dot", &W::q_x_dot, 1e-3, 1e3, "s^2/m^2", "weight on the velocity error", real, log},
        {"q_theta", &W::q_theta, 1e-3, 1e3, "1/rad^2", "weight on the tilt", real, log},
        {"q_theta_dot", &W::q_theta_dot, 1e-3, 1e3, "s^2/rad^2", "weight on the tilt rate", real,
         log},
        {"r", &W::r, 1e-3, 10.0, "1/V^2", "weight on the voltage", real, log},
    }};
    return t;
  }
};

ParameterList twsb_weights() { return TwsbWeights::table().parameters(); }

std::string inverse_square(const std::string& unit) {
  return unit.empty() ? "" : "1/(" + unit + ")^2";
}

// The derived rule: unit weights, six decades of box (only the ratios matter).
ParameterList derived_weights(const PlantShape& shape) {
  ParameterList list;
  for (const Quantity& q : shape.states)
    list.push_back({"q_" + q.name, 1.0, 1e-3, 1e3, inverse_square(q.unit),
                    "weight on the error of " + q.name, ParameterScale::log});
  list.push_back({"r", 1.0, 1e-3, 1e3, inverse_square(shape.input.unit),
                  "weight on the input " + shape.input.name, ParameterScale::log});
  return list;
}

}  // namespace

LqrWeights LqrWeights::from_values(std::span<const double> v, const PlantShape& shape) {
  const ParameterList names = lqr_parameters(shape);
  check_values(names, v, "lqr");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > 0.0))
      throw UsageError("lqr: " + names[i].name + " = " + format_number(v[i]) + " must be positive");
  LqrWeights w{State(shape.states.size()), v.back()};
  for (std::size_t i = 0; i < w.q.size(); ++i) w.q[i] = v[i];
  return w;
}

ParameterList lqr_parameters(const PlantShape& shape) {
  ParameterList derived = derived_weights(shape);
  const ParameterList twsb = twsb_weights();
  return parameter_names(derived) == parameter_names(twsb) ? twsb : derived;
}

State operating_point_lqr_gain(const LinearModel& lin, const PlantShape& shape,
                               const LqrWeights& weights) {
  require_stabilizable(lin, shape, "lqr");
  return diagonal_lqr_gain(lin, weights.q, weights.r);
}

ParameterList LqrFactory::parameters() const { return twsb_weights(); }

ParameterList LqrFactory::parameters_for(const PlantShape& shape) const {
  return lqr_parameters(shape);
}

ParameterList LqrFactory::parameters_for_model(const Plant& model) const {
  const PlantShape& shape = model.shape();
  require_stabilizable(operating_point_linearization(model), shape, "lqr");
  return lqr_parameters(shape);
}

namespace {

// The law of one candidate's weights for the model's shape and linearization.
StateFeedbackLaw law_for(std::span<const double> weights, const PlantShape& shape,
                         const LinearModel& lin) {
  const LqrWeights w = LqrWeights::from_values(weights, shape);
  return make_state_feedback_law(shape, lin, operating_point_lqr_gain(lin, shape, w));
}

}  // namespace

std::unique_ptr<Controller> LqrFactory::create(std::span<const double> weights,
                                               const ControllerSetup& setup) const {
  if (setup.model == nullptr) throw UsageError("lqr: needs a model plant to linearize");
  return std::make_unique<StateFeedbackController>(
      law_for(weights, setup.model->shape(), operating_point_linearization(*setup.model)));
}

std::optional<ControllerLinearization> LqrFactory::linearization(
    std::span<const double> weights, const ControllerSetup& setup) const {
  if (setup.model == nullptr) throw UsageError("lqr: needs a model plant to linearize");
  return ControllerLinearization::static_gain(
      law_for(weights, setup.model->shape(), operating_point_linearization(*setup.model)).gain);
}

std::unique_ptr<ControllerLanes> LqrFactory::create_lanes(const ControllerSetup& setup) const {
  if (setup.model == nullptr) return nullptr;  // create() says why, per candidate
  const PlantShape& shape = setup.model->shape();
  return std::make_unique<StateFeedbackLanes>(
      [&shape, lin = operating_point_linearization(*setup.model)](std::span<const double> w) {
        return law_for(w, shape, lin);
      });
}

}  // namespace tuner::lqr
