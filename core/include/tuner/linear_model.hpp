#pragma once
// Linear-algebra helpers shared by the LQR controller, the tests and stability studies:
// linearizing a plant, solving the continuous algebraic Riccati equation, LQR gains.
//
// This header exposes Eigen: a target that includes it must link Eigen3::Eigen itself (the core
// library links Eigen privately).
#include <Eigen/Core>
#include <array>

#include "tuner/control_export.hpp"
#include "tuner/controller.hpp"
#include "tuner/plant.hpp"
#include "tuner/state.hpp"

namespace tuner {

// ds/dt ~ A (s - s0) + B (Va - u0) around an operating point.
struct LinearModel {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d B = Eigen::Vector4d::Zero();
};

// Jacobians of Plant::derivative (force 0) at (s0, u0) by central differences. The step for
// each variable is 1e-6 * max(1, |value|): near the optimum eps^(1/3) for a smooth derivative,
// which gives about 10 correct digits.
TUNER_CONTROL_EXPORT LinearModel linearize(const Plant& plant, const State& s0, double u0);

// The stabilizing solution X = X^T >= 0 of A^T X + X A - X B R^-1 B^T X + Q = 0.
// Matrix sign function of the Hamiltonian with determinant scaling, polished by Newton-Kleinman
// steps. Throws UsageError for inconsistent sizes or a non-positive-definite R, RunError if the
// iteration does not converge or the result does not stabilize A - B K.
TUNER_CONTROL_EXPORT Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// The residual A^T X + X A - X B R^-1 B^T X + Q (zero for a solution).
TUNER_CONTROL_EXPORT Eigen::MatrixXd care_residual(const Eigen::MatrixXd& A,
                                                   const Eigen::MatrixXd& B,
                                                   const Eigen::MatrixXd& Q,
                                                   const Eigen::MatrixXd& R,
                                                   const Eigen::MatrixXd& X);

// K = R^-1 B^T X with X = solve_care(A, B, Q, R): u = -K x minimizes the integral of
// x^T Q x + u^T R u.
TUNER_CONTROL_EXPORT Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Largest real part of the eigenvalues of M (negative: M is Hurwitz).
TUNER_CONTROL_EXPORT double spectral_abscissa(const Eigen::MatrixXd& M);

// Gains of Va = -K (s - s_ref) in state order [x, x_dot, theta, theta_dot].
using StateGain = std::array<double, 4>;

// The state-feedback law shared by the state-feedback and LQR controllers:
// Va = -K (s - s_ref), s_ref = [x_d, x_d_dot, 0, 0].
TUNER_CONTROL_EXPORT double state_feedback_voltage(const StateGain& K, const State& s,
                                                   const Reference& ref);

// A controller applying state_feedback_voltage with a fixed gain; stateless, so one instance
// per episode costs nothing. Used by the state-feedback and LQR plugins.
class TUNER_CONTROL_EXPORT StateFeedbackController final : public Controller {
 public:
  explicit StateFeedbackController(const StateGain& gain) : gain_(gain) {}
  double update(double t, const State& s, const Reference& ref) override;
  const StateGain& gain() const { return gain_; }

 private:
  StateGain gain_;
};

}  // namespace tuner
