#pragma once
// Linear-algebra helpers shared by the LQR and state-feedback controllers, the tests and
// stability studies: linearizing a plant of any state dimension, checking that its input can
// stabilize it, solving the continuous algebraic Riccati equation, LQR gains, and the
// state-feedback law u = u0 - K (s - s_ref).
//
// This header exposes Eigen: a target that includes it must link Eigen3::Eigen itself (the core
// library links Eigen privately).
#include <Eigen/Core>
#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "tuner/control_export.hpp"
#include "tuner/controller.hpp"
#include "tuner/plant.hpp"
#include "tuner/state.hpp"

namespace tuner {

// ds/dt ~ A (s - s0) + B (u - u0) around an operating point: A is n x n, B has n rows.
struct LinearModel {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
};

// Jacobians of Plant::derivative (disturbance 0) at (s0, u0) by central differences, for the
// state's size n. The step for each variable is 1e-6 * max(1, |value|): near the optimum
// eps^(1/3) for a smooth derivative, which gives about 10 correct digits.
TUNER_CONTROL_EXPORT LinearModel linearize(const Plant& plant, const State& s0, double u0);

// linearize() at the plant's PlantShape::operating_point and operating_input.
TUNER_CONTROL_EXPORT LinearModel operating_point_linearization(const Plant& plant);

// An eigenvalue of A with a real part >= 0 (to rounding) whose mode the input cannot move (the
// Popov-Belevitch-Hautus test: [A - lambda I, B] loses rank), or nullopt when (A, B) is
// stabilizable, which is what a stabilizing LQR gain needs. The rank is judged on A and B each
// scaled to unit norm, with a relative tolerance of 1e-8 (the numeric Jacobians carry about 10
// digits).
TUNER_CONTROL_EXPORT std::optional<std::complex<double>> unstabilizable_eigenvalue(
    const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

// Throws UsageError, one line naming `who`, the eigenvalue and the plant's input, if
// unstabilizable_eigenvalue() finds a mode no feedback can stabilize.
TUNER_CONTROL_EXPORT void require_stabilizable(const LinearModel& model, const PlantShape& shape,
                                               const std::string& who);

// The state j that is exactly the rate of state i in the linear model (row i of A is the unit
// row e_j and B_i = 0: d s_i/dt = s_j, as x_dot for x), or nullopt.
TUNER_CONTROL_EXPORT std::optional<std::size_t> rate_state(const LinearModel& model, std::size_t i);

// The stabilizing solution X = X^T >= 0 of A^T X + X A - X B R^-1 B^T X + Q = 0.
// Matrix sign function of the Hamiltonian with determinant scaling, polished by Newton-Kleinman
// steps (checked against scipy.linalg.solve_continuous_are on every bundled plant by the
// care_vs_scipy test). Throws UsageError for inconsistent sizes or a non-positive-definite R,
// RunError if the iteration does not converge or the result does not stabilize A - B K.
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

// The LQR gain (one per state) of a single-input linear model for Q = diag(q), R = r.
TUNER_CONTROL_EXPORT State diagonal_lqr_gain(const LinearModel& model, const State& q, double r);

// Largest real part of the eigenvalues of M (negative: M is Hurwitz).
TUNER_CONTROL_EXPORT double spectral_abscissa(const Eigen::MatrixXd& M);

// u = u_ref - K (s - s_ref), K one gain per state (inline storage: nothing allocated per step),
// (s_ref, u_ref) the model's steady state for the reference r (zero-offset tracking):
// - for a tracked state the dynamics do not depend on (twsb's x, the dc-motor's theta: column
//   `tracked` of A is zero), s_ref is the operating point with the tracked state replaced by r,
//   u_ref the operating input (`feedforward` false);
// - otherwise (maglev's gap) s_ref = s0 + Nx (r - s0[tracked]), u_ref = u0 + Nu (r - s0[tracked])
//   with A Nx + B Nu = 0, Nx[tracked] = 1: the linearization's equilibrium at the reference
//   (`feedforward` true; steady_state_map()).
// If the tracked state has a rate state (rate_state()), that one's target is the reference's
// rate: for twsb s_ref = [x_d, x_d_dot, 0, 0].
struct TUNER_CONTROL_EXPORT StateFeedbackLaw {
  State gain;
  State operating_point;
  double operating_input = 0.0;
  std::size_t tracked = 0;
  std::optional<std::size_t> tracked_rate;
  // API 5: the steady-state map (Nx, Nu) per unit of r - s0[tracked], used when `feedforward`.
  bool feedforward = false;
  State steady_state;
  double steady_input = 0.0;

  // s_ref[i] and u_ref for reference ref: the lane kernel uses the same two, so it keeps the
  // scalar law's bits.
  double target(std::size_t i, const Reference& ref) const {
    double t = operating_point[i];
    if (feedforward)
      t = operating_point[i] + steady_state[i] * (ref.value - operating_point[tracked]);
    else if (i == tracked)
      t = ref.value;
    if (tracked_rate && i == *tracked_rate) t = ref.rate;
    return t;
  }
  double reference_input(const Reference& ref) const {
    return feedforward ? operating_input + steady_input * (ref.value - operating_point[tracked])
                       : operating_input;
  }
  double input(const State& s, const Reference& ref) const;
};

// The steady state per unit of tracked output of a linear model: (Nx, Nu) with A Nx + B Nu = 0
// and Nx[tracked] = 1, or nullopt when no equilibrium holds the tracked state away from the
// operating point (the bordered matrix [A B; e_tracked^T 0] is singular to 1e-12 relative).
TUNER_CONTROL_EXPORT std::optional<std::pair<State, double>> steady_state_map(
    const LinearModel& model, std::size_t tracked);

// The law with gain K for a plant of this shape (its operating point, operating input and
// tracked state) and operating-point linearization (the tracked state's rate). Throws UsageError
// if K's size is not the state's.
TUNER_CONTROL_EXPORT StateFeedbackLaw make_state_feedback_law(const PlantShape& shape,
                                                              const LinearModel& lin,
                                                              const State& gain);

// K as an n-vector, from a 1 x n Eigen row (lqr_gain's result).
TUNER_CONTROL_EXPORT State to_gain(const Eigen::MatrixXd& K);

// A controller applying a StateFeedbackLaw; stateless, so one instance per episode costs
// nothing. Used by the state-feedback and LQR plugins.
class TUNER_CONTROL_EXPORT StateFeedbackController final : public Controller {
 public:
  explicit StateFeedbackController(StateFeedbackLaw law) : law_(std::move(law)) {}
  double update(double t, const State& s, const Reference& ref) override;
  const StateFeedbackLaw& law() const { return law_; }

 private:
  StateFeedbackLaw law_;
};

}  // namespace tuner
