#include "lqi.hpp"

#include <Eigen/Core>

#include "lqr.hpp"
#include "tuner/error.hpp"

namespace tuner::lqi {

namespace {

std::string integral_unit(const Quantity& tracked) {
  return tracked.unit.empty() ? "1/s^2" : "1/(" + tracked.unit + " s)^2";
}

// The integral state of one episode, updated once per control step (rectangle rule: the error
// at t counts for [t, t + dt)), so the input at t uses the integral up to t.
class LqiController final : public Controller {
 public:
  LqiController(LqiLaw law, double dt) : law_(std::move(law)), dt_(dt) {}
  double update(double /*t*/, const State& s, const Reference& ref) override {
    const double u = law_.law.input(s, ref) - law_.integral_gain * integral_;
    integral_ += (s[law_.law.tracked] - ref.value) * dt_;
    return u;
  }

 private:
  LqiLaw law_;
  double dt_;
  double integral_ = 0.0;
};

}  // namespace

ParameterList lqi_parameters(const PlantShape& shape) {
  ParameterList list = lqr::lqr_parameters(shape);
  const Quantity& tracked = shape.states.at(shape.tracked_state);
  list.push_back({"q_integral", 1.0, 1e-3, 1e6, integral_unit(tracked),
                  "weight on the integral of the tracking error " + tracked.name + " - r",
                  ParameterScale::log});
  return list;
}

LqiLaw lqi_law(std::span<const double> weights, const PlantShape& shape, const LinearModel& lin) {
  if (weights.empty()) throw UsageError("lqi: no weights");
  check_values(lqi_parameters(shape), weights, "lqi");
  const double q_integral = weights.back();
  if (!(q_integral > 0.0)) throw UsageError("lqi: q_integral must be positive");
  const lqr::LqrWeights w = lqr::LqrWeights::from_values(weights.first(weights.size() - 1), shape);
  const Eigen::Index n = lin.A.rows();
  // The augmented model: [s; w]' = [A 0; e_tracked^T 0] [s; w] + [B; 0] u.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  A.topLeftCorner(n, n) = lin.A;
  A(n, static_cast<Eigen::Index>(shape.tracked_state)) = 1.0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n + 1, 1);
  B.topRows(n) = lin.B;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (Eigen::Index i = 0; i < n; ++i) Q(i, i) = w.q[static_cast<std::size_t>(i)];
  Q(n, n) = q_integral;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, w.r);
  const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
  State gain(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) gain[static_cast<std::size_t>(i)] = K(0, i);
  return {make_state_feedback_law(shape, lin, gain), K(0, n)};
}

ParameterList LqiFactory::parameters() const {
  ParameterList list = lqr::LqrFactory().parameters();
  list.push_back({"q_integral", 1.0, 1e-3, 1e6, "1/(m s)^2",
                  "weight on the integral of the tracking error x - r", ParameterScale::log});
  return list;
}

ParameterList LqiFactory::parameters_for(const PlantShape& shape) const {
  return lqi_parameters(shape);
}

ParameterList LqiFactory::parameters_for_model(const Plant& model) const {
  require_stabilizable(operating_point_linearization(model), model.shape(), "lqi");
  return lqi_parameters(model.shape());
}

std::unique_ptr<Controller> LqiFactory::create(std::span<const double> weights,
                                               const ControllerSetup& setup) const {
  if (setup.model == nullptr) throw UsageError("lqi: needs a model plant to linearize");
  return std::make_unique<LqiController>(
      lqi_law(weights, setup.model->shape(), operating_point_linearization(*setup.model)),
      setup.dt);
}

}  // namespace tuner::lqi
