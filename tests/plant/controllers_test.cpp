// The baseline controllers on the nominal robot: LQR balances it, its gain is optimal for the
// linearized robot, and the state-feedback defaults and box fit that gain.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "lqr.hpp"
#include "state_feedback.hpp"
#include "tuner/error.hpp"
#include "tuner/linear_model.hpp"
#include "tuner/registry.hpp"
#include "twsb_test_support.hpp"

namespace tuner {
namespace {

Eigen::RowVector4d as_row(const State& k) { return {k[0], k[1], k[2], k[3]}; }

// The LQR gain of the robot for the lqr defaults (q_x, q_x_dot, q_theta, q_theta_dot, r).
State twsb_lqr_gain(const Plant& plant) {
  const std::vector<double> w = default_values(lqr::LqrFactory().parameters_for(plant.shape()));
  return lqr::operating_point_lqr_gain(operating_point_linearization(plant), plant.shape(),
                                       lqr::LqrWeights::from_values(w, plant.shape()));
}

TEST(Lqr, BringsTheRobotUprightFromATilt) {
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const lqr::LqrFactory factory;
  const ControllerSetup setup{&plant, 1e-3};
  auto controller = factory.create(default_values(factory.parameters()), setup);
  State s{0.0, 0.0, 0.1, 0.0};
  const Reference hold{0.0, 0.0, 0.0};
  double max_tilt = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * setup.dt;
    const double voltage = plant.limit_input(controller->update(t, s, hold));
    s = plant.step(s, {voltage, plant.disturbance(t)}, setup.dt);
    max_tilt = std::max(max_tilt, std::abs(s[2]));
  }
  EXPECT_LT(std::abs(s[2]), 1e-3);
  EXPECT_LT(max_tilt, 0.5);        // never close to a fall
  EXPECT_LT(std::abs(s[0]), 1.0);  // and it stays near where it started
}

TEST(Lqr, GainSolvesTheRiccatiEquationAndStabilizes) {
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const LinearModel lin = linearize(plant, State{0, 0, 0, 0}, 0.0);
  const std::vector<double> w = default_values(lqr::LqrFactory().parameters_for(plant.shape()));
  ASSERT_EQ(w, (std::vector<double>{100.0, 10.0, 1.0, 1.0, 0.1}));  // today's twsb defaults
  const Eigen::Matrix4d Q = Eigen::Vector4d(w[0], w[1], w[2], w[3]).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, w[4]);
  const Eigen::MatrixXd X = solve_care(lin.A, lin.B, Q, R);
  EXPECT_LT(care_residual(lin.A, lin.B, Q, R, X).norm(), 1e-9 * X.norm());
  EXPECT_LT((X - X.transpose()).norm(), 1e-12 * X.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(X).eigenvalues().minCoeff(), 0.0);

  const State K = twsb_lqr_gain(plant);
  const Eigen::Matrix4d closed = lin.A - lin.B * as_row(K);
  EXPECT_LT(spectral_abscissa(closed), -0.5);  // measured -1.097
  // A growing tilt must be met with a voltage that drives the wheels under the body.
  EXPECT_LT(K[2], 0.0);
}

TEST(Lqr, ReturnDifferenceIsAtLeastOne) {
  // Kalman's inequality, which only an optimal single-input gain satisfies:
  // |1 + K (jwI - A)^-1 B| >= 1 at every frequency (hence the 60 degree phase margin).
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const LinearModel lin = linearize(plant, State{0, 0, 0, 0}, 0.0);
  const Eigen::RowVector4cd K = as_row(twsb_lqr_gain(plant)).cast<std::complex<double>>();
  for (double w = 1e-3; w < 1e3; w *= 1.1) {
    const Eigen::Matrix4cd jw_minus_a =
        std::complex<double>(0.0, w) * Eigen::Matrix4cd::Identity() -
        lin.A.cast<std::complex<double>>();
    const Eigen::Vector4cd resolvent_b =
        jw_minus_a.partialPivLu().solve(lin.B.cast<std::complex<double>>());
    EXPECT_GE(std::abs(1.0 + (K * resolvent_b)(0)), 1.0 - 1e-6) << "w = " << w;
  }
}

TEST(Lqr, RefusesBadWeightsAndAMissingModel) {
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const lqr::LqrFactory factory;
  std::vector<double> weights = default_values(factory.parameters());
  EXPECT_THROW(factory.create(weights, ControllerSetup{nullptr, 1e-3}), UsageError);
  weights[4] = 0.0;  // r
  try {
    factory.create(weights, ControllerSetup{&plant, 1e-3});
    FAIL() << "r = 0 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("r = 0"), std::string::npos) << e.what();
  }
}

TEST(StateFeedback, DefaultsStabilizeAndTheBoxHoldsTheLqrGain) {
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const ParameterList params = state_feedback::StateFeedbackFactory().parameters();
  ASSERT_EQ(params.size(), 4u);
  EXPECT_EQ(params[0].name, "k_x");
  EXPECT_EQ(params[1].name, "k_x_dot");
  EXPECT_EQ(params[2].name, "k_theta");
  EXPECT_EQ(params[3].name, "k_theta_dot");

  const LinearModel lin = linearize(plant, State{0, 0, 0, 0}, 0.0);
  const std::vector<double> d = default_values(params);
  const Eigen::RowVector4d defaults(d[0], d[1], d[2], d[3]);
  EXPECT_LT(spectral_abscissa(lin.A - lin.B * defaults), 0.0);

  const State K = twsb_lqr_gain(plant);
  for (std::size_t i = 0; i < 4; ++i) {
    // Both signs allowed, and the LQR gain inside with a margin of its own size on each side.
    EXPECT_LT(params[i].lower, 0.0);
    EXPECT_GT(params[i].upper, 0.0);
    EXPECT_LT(params[i].lower, 2.0 * K[i]) << params[i].name;
    EXPECT_GT(params[i].upper, -K[i]) << params[i].name;
  }
}

TEST(TwsbLayout, KeepsTheHandPickedNamesDefaultsAndBoxes) {
  // For the robot, parameters_for (and parameters_for_model) are today's lists exactly, so old
  // configurations (--fix k_theta=...) and reports keep working.
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const lqr::LqrFactory lqr;
  const state_feedback::StateFeedbackFactory sf;
  for (const ControllerFactory* f :
       {static_cast<const ControllerFactory*>(&lqr), static_cast<const ControllerFactory*>(&sf)}) {
    const ParameterList expected = f->parameters();
    for (const ParameterList& got :
         {f->parameters_for(plant.shape()), f->parameters_for_model(plant)}) {
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].name, expected[i].name);
        EXPECT_EQ(got[i].default_value, expected[i].default_value) << got[i].name;
        EXPECT_EQ(got[i].lower, expected[i].lower) << got[i].name;
        EXPECT_EQ(got[i].upper, expected[i].upper) << got[i].name;
        EXPECT_EQ(got[i].scale, expected[i].scale) << got[i].name;
      }
    }
  }
  EXPECT_EQ(parameter_names(lqr.parameters()), "q_x, q_x_dot, q_theta, q_theta_dot, r");
}

TEST(StateFeedback, HoldsTheRobotAtATarget) {
  // From rest at x = 0 to x_d = 1 m with the default gains: settles there, upright.
  const twsb::TwsbPlant plant = twsb::testing::make_twsb();
  const state_feedback::StateFeedbackFactory factory;
  auto controller = factory.create(default_values(factory.parameters()), {&plant, 1e-3});
  State s{0, 0, 0, 0};
  for (int k = 0; k < 10000; ++k)
    s = plant.step(s, {controller->update(k * 1e-3, s, {1.0, 0.0, 0.0}), 0.0}, 1e-3);
  EXPECT_NEAR(s[0], 1.0, 0.02);
  EXPECT_NEAR(s[2], 0.0, 1e-3);
}

TEST(Plugins, LoadByTheirNames) {
  const PluginRegistry registry({TUNER_TEST_PLUGIN_DIR});
  const auto plant_factory = registry.plant("twsb");
  ASSERT_NE(plant_factory, nullptr);
  const auto plant = make_plant(plant_factory, default_values(plant_factory->parameters()));
  EXPECT_GT(plant->derivative(State{0, 0, 0, 0}, {1.0, 0.0})[1], 0.0);
  for (const char* name : {"state-feedback", "lqr"}) {
    const auto controller = registry.controller(name);
    ASSERT_NE(controller, nullptr) << name;
    EXPECT_NO_THROW(
        controller->create(default_values(controller->parameters()), {plant.get(), 1e-3}))
        << name;
  }
}

}  // namespace
}  // namespace tuner
