// The linear-algebra helpers against problems with known answers.
#include "tuner/linear_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "tuner/error.hpp"
#include "twsb_test_support.hpp"

namespace tuner {
namespace {

TEST(SolveCare, ScalarHasTheClosedFormSolution) {
  // a = 1, b = 1, q = 1, r = 1: 2x - x^2 + 1 = 0, stabilizing root x = 1 + sqrt(2).
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  const Eigen::MatrixXd X = solve_care(one, one, one, one);
  EXPECT_NEAR(X(0, 0), 1.0 + std::sqrt(2.0), 1e-12);
}

TEST(SolveCare, DoubleIntegratorHasTheTextbookGain) {
  // x_dd = u, Q = I, R = 1: X = [[sqrt3, 1], [1, sqrt3]], K = [1, sqrt3]
  // (the closed loop s^2 + sqrt3 s + 1, damping sqrt3/2).
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Ones(1, 1);
  const Eigen::MatrixXd X = solve_care(A, B, Q, R);
  const double s3 = std::sqrt(3.0);
  EXPECT_NEAR(X(0, 0), s3, 1e-12);
  EXPECT_NEAR(X(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(X(1, 0), 1.0, 1e-12);
  EXPECT_NEAR(X(1, 1), s3, 1e-12);
  const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
  EXPECT_NEAR(K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(K(0, 1), s3, 1e-12);
}

TEST(SolveCare, RefusesAnUncontrollableUnstableMode) {
  // The mode at +1 cannot be reached by the input: no stabilizing solution exists.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  EXPECT_THROW(solve_care(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Ones(1, 1)),
               RunError);
}

TEST(SolveCare, RefusesBadSizesAndIndefiniteR) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(2, 1);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(solve_care(A, B, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Ones(1, 1)),
               UsageError);
  EXPECT_THROW(solve_care(A, B, Q, -Eigen::MatrixXd::Ones(1, 1)), UsageError);
}

TEST(Linearize, MatchesTheHandLinearizedRobot) {
  // At the upright, at rest, with D = a11 a22 - (m Lg)^2, c = 2 Km / R and torque c (Va - Ke
  // x_dot / r), eliminating the accelerations from the two equations gives
  //   d x_dd / d Va     =  c (a22 / r + m Lg) / D      d theta_dd / d Va     = -c (a11 + m Lg / r)
  //   / D d x_dd / d theta  = -(m Lg)^2 g / D              d theta_dd / d theta  =  a11 m g Lg / D
  // and d/d x_dot = -(Ke / r) d/d Va.
  const twsb::TwsbPlant p = twsb::testing::make_twsb({{"M", 4.0}, {"y", 1.7}});
  const double m_lg = p.mass() * p.lg();
  const double g = p.parameters().g;
  const double D = p.a11() * p.a22() - m_lg * m_lg;
  const double c = 2.0 * p.parameters().Km / p.parameters().R;
  const double r = p.parameters().r;
  const double ke = p.parameters().Ke;
  const double bx = c * (p.a22() / r + m_lg) / D;
  const double bt = -c * (p.a11() + m_lg / r) / D;
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0,                               //
      0, -ke / r * bx, -m_lg * m_lg * g / D, 0,  //
      0, 0, 0, 1,                                //
      0, -ke / r * bt, p.a11() * m_lg * g / D, 0;
  const Eigen::Vector4d B(0, bx, 0, bt);
  const LinearModel lin = linearize(p, State{0, 0, 0, 0}, 0.0);
  ASSERT_EQ(lin.A.rows(), 4);
  EXPECT_LT((lin.A - A).cwiseAbs().maxCoeff(), 1e-7 * A.cwiseAbs().maxCoeff()) << lin.A;
  EXPECT_LT((lin.B - B).cwiseAbs().maxCoeff(), 1e-7 * B.cwiseAbs().maxCoeff()) << lin.B;
}

TEST(StateFeedbackLaw, IsMinusGainTimesErrorForTheRobot) {
  // The twsb law: s_ref = [x_d, x_d_dot, 0, 0] (x_dot is x's rate state), u0 = 0:
  // Va = -(1 (1 - 0.5) + 2 (1 - 0.25) + 3 * 1 + 4 * 1) = -(0.5 + 1.5 + 3 + 4) = -9.
  const twsb::TwsbPlant p = twsb::testing::make_twsb();
  const StateFeedbackLaw law =
      make_state_feedback_law(p.shape(), operating_point_linearization(p), State{1, 2, 3, 4});
  ASSERT_EQ(law.tracked_rate, std::optional<std::size_t>(1));
  EXPECT_DOUBLE_EQ(law.input(State{1, 1, 1, 1}, Reference{0.5, 0.25, 7.0}), -9.0);
  StateFeedbackController controller(law);
  EXPECT_DOUBLE_EQ(controller.update(3.0, State{0.5, 0.25, 0, 0}, Reference{0.5, 0.25, 0}), 0.0);
}

}  // namespace
}  // namespace tuner
