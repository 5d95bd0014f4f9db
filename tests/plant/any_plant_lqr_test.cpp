// LQR and state feedback for plants of any state dimension: linearization, stabilizability,
// the law u = u0 - K (s - s_ref), the derived parameters, and the one-line refusal at start of a
// plant no feedback can stabilize. The plants are linear test doubles (tests/support).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "lqr.hpp"
#include "state_feedback.hpp"
#include "support/linear_plant.hpp"
#include "tuner/error.hpp"
#include "tuner/linear_model.hpp"

namespace tuner {
namespace {

using testing::integrator_chain;
using testing::LinearPlant;

std::vector<double> defaults_for(const ControllerFactory& factory, const Plant& model) {
  return default_values(factory.parameters_for_model(model));
}

Eigen::RowVectorXd as_row(const State& k) {
  return Eigen::Map<const Eigen::RowVectorXd>(k.data(), static_cast<Eigen::Index>(k.size()));
}

// A plant with an unstable mode the input cannot reach: s0' = s0, s1' = -s1 + u.
LinearPlant unstabilizable_plant() {
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, 0, -1;
  return LinearPlant(A, Eigen::Vector2d(0, 1));
}

TEST(LinearizeAnyPlant, RecoversTheMatricesOfASixStatePlant) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(6, 6);
  const Eigen::VectorXd B = Eigen::VectorXd::Random(6);
  const LinearPlant plant(A, B);
  const LinearModel lin = operating_point_linearization(plant);
  ASSERT_EQ(lin.A.rows(), 6);
  ASSERT_EQ(lin.B.size(), 6);
  EXPECT_LT((lin.A - A).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((lin.B - B).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Stabilizable, FindsTheModeTheInputCannotMove) {
  const LinearModel bad = operating_point_linearization(unstabilizable_plant());
  const auto lambda = unstabilizable_eigenvalue(bad.A, bad.B);
  ASSERT_TRUE(lambda.has_value());
  EXPECT_NEAR(lambda->real(), 1.0, 1e-12);
  // The same plant with the uncontrollable mode stable needs nothing of the input.
  Eigen::MatrixXd A(2, 2);
  A << -1, 0, 0, 1;
  EXPECT_FALSE(unstabilizable_eigenvalue(A, Eigen::Vector2d(0, 1)).has_value());
  // A chain of integrators (eigenvalue 0, n-fold) is controllable at any length.
  for (std::size_t n : {1u, 2u, 6u, 12u}) {
    const LinearModel chain = operating_point_linearization(integrator_chain(n, 0.5));
    EXPECT_FALSE(unstabilizable_eigenvalue(chain.A, chain.B).has_value()) << n;
  }
  // A state padded on with no dynamics and no input (the 2-state motor padded to 4 of issue 14)
  // is an uncontrollable mode at 0.
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(3, 3);
  padded(0, 0) = -2.0;
  padded(0, 1) = 1.0;
  EXPECT_TRUE(unstabilizable_eigenvalue(padded, Eigen::Vector3d(1, 0, 0)).has_value());
}

TEST(Stabilizable, RefusalIsOneLineNamingTheEigenvalueAndTheInput) {
  const LinearPlant plant = unstabilizable_plant();
  for (const ControllerFactory* factory : std::initializer_list<const ControllerFactory*>{
           new lqr::LqrFactory, new state_feedback::StateFeedbackFactory}) {
    try {
      factory->parameters_for_model(plant);
      ADD_FAILURE() << "an unstabilizable plant accepted";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_NE(what.find("not stabilizable"), std::string::npos) << what;
      EXPECT_NE(what.find("eigenvalue 1 "), std::string::npos) << what;
      EXPECT_NE(what.find("input u"), std::string::npos) << what;
    }
    delete factory;
  }
}

TEST(RateState, IsTheStateWhoseValueIsTheTrackedStatesDerivative) {
  const LinearModel chain = operating_point_linearization(integrator_chain(3));
  EXPECT_EQ(rate_state(chain, 0), std::optional<std::size_t>(1));
  EXPECT_EQ(rate_state(chain, 1), std::optional<std::size_t>(2));
  EXPECT_FALSE(rate_state(chain, 2).has_value());  // s2' = u: driven by the input
  // A speed with friction (w' = -w + u) has no rate state.
  const LinearModel motor = operating_point_linearization(
      LinearPlant(-Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1)));
  EXPECT_FALSE(rate_state(motor, 0).has_value());
}

TEST(StateFeedbackLaw, IsOperatingInputMinusGainTimesErrorFromTheReference) {
  // s_ref = [r.value, r.rate, 0.5 (operating point)], u0 = 2:
  // u = 2 - (1 (1 - 0.5) + 2 (1 - 0.25) + 3 (1 - 0.5)) = 2 - (0.5 + 1.5 + 1.5) = -1.5.
  StateFeedbackLaw law{State{1, 2, 3}, State{9, 9, 0.5}, 2.0, 0, 1};
  EXPECT_DOUBLE_EQ(law.input(State{1, 1, 1}, Reference{0.5, 0.25, 7.0}), -1.5);
  // Without a rate state the reference's rate does not enter: s_ref[1] is the operating point.
  law.tracked_rate.reset();
  EXPECT_DOUBLE_EQ(law.input(State{1, 1, 1}, Reference{0.5, 0.25, 7.0}), 2.0 - (0.5 - 16.0 + 1.5));
}

TEST(Lqr, NamesOneWeightPerStateAndStabilizesAnyDimension) {
  const lqr::LqrFactory factory;
  for (std::size_t n : {1u, 2u, 3u, 6u, 12u}) {
    const LinearPlant plant = integrator_chain(n, 1.0);  // unstable open loop
    const ParameterList params = factory.parameters_for_model(plant);
    ASSERT_EQ(params.size(), n + 1);
    EXPECT_EQ(params.front().name, "q_s0");
    EXPECT_EQ(params.back().name, "r");
    for (const ParameterSpec& p : params) {
      EXPECT_EQ(p.scale, ParameterScale::log) << p.name;
      EXPECT_DOUBLE_EQ(p.default_value, 1.0) << p.name;
    }
    auto controller = factory.create(default_values(params), {&plant, 1e-3, &plant.shape()});
    const auto* sf = dynamic_cast<const StateFeedbackController*>(controller.get());
    ASSERT_NE(sf, nullptr);
    const LinearModel lin = operating_point_linearization(plant);
    EXPECT_LT(spectral_abscissa(lin.A - lin.B * as_row(sf->law().gain)), 0.0) << n;
  }
}

TEST(Lqr, GainIsTheRiccatiSolutionsForTheGivenWeights) {
  // The double integrator s0'' = u with Q = diag(q0, q1), R = r has K = [sqrt(q0/r),
  // sqrt(q1/r + 2 sqrt(q0/r))] (the closed form of the 2x2 Riccati equation).
  const LinearPlant plant = integrator_chain(2);
  const std::vector<double> w{4.0, 3.0, 0.25};
  auto controller = lqr::LqrFactory().create(w, {&plant, 1e-3, &plant.shape()});
  const State& K = dynamic_cast<const StateFeedbackController&>(*controller).law().gain;
  const double k0 = std::sqrt(4.0 / 0.25);
  EXPECT_NEAR(K[0], k0, 1e-9);
  EXPECT_NEAR(K[1], std::sqrt(3.0 / 0.25 + 2.0 * k0), 1e-9);
}

TEST(Lqr, RefusesAWeightThatIsNotPositiveNamingIt) {
  const LinearPlant plant = integrator_chain(3);
  try {
    lqr::LqrFactory().create(std::vector<double>{1.0, 0.0, 1.0, 1.0}, {&plant, 1e-3});
    FAIL() << "q_s1 = 0 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("q_s1 = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(lqr::LqrFactory().create(std::vector<double>{1.0, 1.0}, {&plant, 1e-3}),
               UsageError);  // 2 weights for 3 states and r
}

TEST(StateFeedback, DerivedDefaultsAreTheUnitWeightLqrGainInsideTheirBox) {
  const LinearPlant plant = integrator_chain(4, 2.0);
  const ParameterList params = state_feedback::StateFeedbackFactory().parameters_for_model(plant);
  ASSERT_EQ(params.size(), 4u);
  const LinearModel lin = operating_point_linearization(plant);
  const State K = diagonal_lqr_gain(lin, State{1, 1, 1, 1}, 1.0);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(params[i].name, "k_s" + std::to_string(i));
    EXPECT_EQ(params[i].unit, "V/(u)");
    EXPECT_DOUBLE_EQ(params[i].default_value, K[i]);
    // From -1 to 10 times the gain: the gain's sign gets the long side.
    EXPECT_DOUBLE_EQ(std::signbit(K[i]) ? params[i].lower : params[i].upper, 10.0 * K[i]);
    EXPECT_DOUBLE_EQ(std::signbit(K[i]) ? params[i].upper : params[i].lower, -K[i]);
  }
  EXPECT_LT(spectral_abscissa(lin.A - lin.B * as_row(K)), 0.0);
}

TEST(StateFeedback, TracksTheReferenceOnTheTrackedStateOfASixStatePlant) {
  // Six integrators: s0 tracks a 1.0 step with the derived defaults and stays there.
  const LinearPlant plant = integrator_chain(6);
  const state_feedback::StateFeedbackFactory factory;
  auto controller = factory.create(defaults_for(factory, plant), {&plant, 1e-2, &plant.shape()});
  State s(6);
  for (int k = 0; k < 6000; ++k)
    s = plant.step(s, {controller->update(k * 1e-2, s, {1.0, 0.0, 0.0}), 0.0}, 1e-2);
  EXPECT_NEAR(s[0], 1.0, 1e-6);
  for (std::size_t i = 1; i < 6; ++i) EXPECT_NEAR(s[i], 0.0, 1e-6) << i;
}

TEST(StateFeedback, RefusesTheWrongNumberOfGains) {
  const LinearPlant plant = integrator_chain(3);
  EXPECT_THROW(
      state_feedback::StateFeedbackFactory().create(std::vector<double>{1, 2}, {&plant, 1e-3}),
      UsageError);
  EXPECT_THROW(
      state_feedback::StateFeedbackFactory().create(std::vector<double>{1, 2, 3}, {nullptr, 1e-3}),
      UsageError);
}

}  // namespace
}  // namespace tuner
