#pragma once
// Linear-algebra helpers shared by the LQR controller, the tests and stability studies:
// linearizing a plant, solving the continuous algebraic Riccati equation, LQR gains.
//
// This header exposes Eigen: a target that includes it must link Eigen3::Eigen itself (the core
// library links Eigen privately).
#include <Eigen/Core>
#include <optional>

#include "tuner/controller.hpp"
#include "tuner/plant.hpp"
#include "tuner/state.hpp"

namespace tuner {

// ds/dt ~ A (s - s0) + B (u - u0) around an operating point; n x n and n x 1.
struct LinearModel {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
};

// Jacobians of Plant::derivative (disturbance 0) at (s0, u0) by central differences. The step for
// each variable is 1e-6 * max(1, |value|): near the optimum eps^(1/3) for a smooth derivative,
// which gives about 10 correct digits.
LinearModel linearize(const Plant& plant, const State& s0, double u0);

// The stabilizing solution X = X^T >= 0 of A^T X + X A - X B R^-1 B^T X + Q = 0.
// Matrix sign function of the Hamiltonian with determinant scaling, polished by Newton-Kleinman
// steps. Throws UsageError for inconsistent sizes or a non-positive-definite R, RunError if the
// iteration does not converge or the result does not stabilize A - B K.
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// The residual A^T X + X A - X B R^-1 B^T X + Q (zero for a solution).
Eigen::MatrixXd care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                              const Eigen::MatrixXd& X);

// K = R^-1 B^T X with X = solve_care(A, B, Q, R): u = -K x minimizes the integral of
// x^T Q x + u^T R u.
Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Largest real part of the eigenvalues of M (negative: M is Hurwitz).
double spectral_abscissa(const Eigen::MatrixXd& M);

// Gains of u = u0 - K (s - s_ref), one per state, in state order.
using StateGain = State;

// Where the reference enters s_ref: r at the tracked state, r's rate at `rate` (if any).
struct ReferenceSlots {
  std::size_t value = 0;
  std::optional<std::size_t> rate;
};

// The tracked state, and for a position-and-tilt plant tracking its position, the velocity.
ReferenceSlots reference_slots(const PlantShape& shape);

// The state-feedback law shared by the state-feedback and LQR controllers: -K (s - s_ref), with
// s_ref the operating point s0 but for the reference's slots.
double state_feedback_input(const StateGain& K, const State& s, const State& s0,
                            const ReferenceSlots& slots, const Reference& ref);

// A controller applying u0 + state_feedback_input with a fixed gain; stateless, so one instance
// per episode costs nothing. Used by the state-feedback and LQR plugins.
class StateFeedbackController final : public Controller {
 public:
  StateFeedbackController(const StateGain& gain, const State& s0, double u0,
                          const ReferenceSlots& slots)
      : gain_(gain), s0_(s0), u0_(u0), slots_(slots) {}
  // For a plant of this shape: its operating point and input, its reference slots.
  StateFeedbackController(const StateGain& gain, const PlantShape& shape)
      : StateFeedbackController(gain, shape.operating_point, shape.operating_input,
                                reference_slots(shape)) {}
  double update(double t, const State& s, const Reference& ref) override;
  const StateGain& gain() const { return gain_; }

 private:
  StateGain gain_;
  State s0_;
  double u0_ = 0.0;
  ReferenceSlots slots_;
};

}  // namespace tuner
