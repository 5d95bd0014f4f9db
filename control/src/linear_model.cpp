#include "tuner/linear_model.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

namespace {

Eigen::VectorXd to_vector(const State& s) {
  return Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
}

double difference_step(double value) { return 1e-6 * std::max(1.0, std::abs(value)); }

// X solving Ac^T X + X Ac + C = 0, through the Kronecker form (fine for the small n of plants).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C) {
  const Eigen::Index n = Ac.rows();
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n * n, n * n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  // Column-major vec: vec(Ac^T X) = (I kron Ac^T) vec X, vec(X Ac) = (Ac^T kron I) vec X.
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      L.block(i * n, j * n, n, n) += I(i, j) * Ac.transpose() + Ac(j, i) * I;
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  const Eigen::VectorXd x = L.partialPivLu().solve(rhs);
  Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

double relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& X,
                         const Eigen::MatrixXd& residual) {
  const double scale = Q.norm() + 2.0 * A.norm() * X.norm() + G.norm() * X.squaredNorm();
  return residual.norm() / std::max(scale, 1e-300);
}

}  // namespace

LinearModel linearize(const Plant& plant, const State& s0, double u0) {
  const auto n = static_cast<Eigen::Index>(s0.size());
  LinearModel model{Eigen::MatrixXd(n, n), Eigen::VectorXd(n)};
  {
    // Row major, as Plant::linearization writes it.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> a(n, n);
    if (plant.linearization(s0, u0, std::span<double>(a.data(), static_cast<std::size_t>(n * n)),
                            std::span<double>(model.B.data(), static_cast<std::size_t>(n)))) {
      model.A = a;
      return model;
    }
  }
  for (std::size_t j = 0; j < s0.size(); ++j) {
    const double h = difference_step(s0[j]);
    State plus = s0, minus = s0;
    plus[j] += h;
    minus[j] -= h;
    model.A.col(static_cast<Eigen::Index>(j)) = (to_vector(plant.derivative(plus, {u0, 0.0})) -
                                                 to_vector(plant.derivative(minus, {u0, 0.0}))) /
                                                (2.0 * h);
  }
  const double h = difference_step(u0);
  model.B = (to_vector(plant.derivative(s0, {u0 + h, 0.0})) -
             to_vector(plant.derivative(s0, {u0 - h, 0.0}))) /
            (2.0 * h);
  return model;
}

LinearModel operating_point_linearization(const Plant& plant) {
  const PlantShape& shape = plant.shape();
  return linearize(plant, shape.operating_point, shape.operating_input);
}

std::optional<std::complex<double>> unstabilizable_eigenvalue(const Eigen::MatrixXd& A,
                                                              const Eigen::MatrixXd& B) {
  const Eigen::Index n = A.rows();
  const double a = std::max(A.norm(), std::numeric_limits<double>::min());
  const double b = B.norm();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) throw RunError("the eigenvalues of A did not converge");
  constexpr double kTolerance = 1e-8;
  for (const std::complex<double>& lambda : solver.eigenvalues()) {
    if (lambda.real() < -kTolerance * a) continue;  // a stable mode needs no input
    if (b == 0.0) return lambda;
    Eigen::MatrixXcd pencil(n, n + B.cols());
    pencil << (A.cast<std::complex<double>>() - lambda * Eigen::MatrixXcd::Identity(n, n)) / a,
        B.cast<std::complex<double>>() / b;
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pencil);
    if (svd.singularValues().minCoeff() < kTolerance) return lambda;
  }
  return std::nullopt;
}

void require_stabilizable(const LinearModel& model, const PlantShape& shape,
                          const std::string& who) {
  const auto lambda = unstabilizable_eigenvalue(model.A, model.B);
  if (!lambda) return;
  std::string eigenvalue = format_number(lambda->real());
  if (lambda->imag() != 0.0)
    eigenvalue +=
        (lambda->imag() > 0.0 ? " + " : " - ") + format_number(std::abs(lambda->imag())) + "i";
  throw UsageError(who +
                   ": the plant's linearization at its operating point is not "
                   "stabilizable: its mode at eigenvalue " +
                   eigenvalue + " (real part >= 0) is not moved by the input " + shape.input.name);
}

std::optional<std::size_t> rate_state(const LinearModel& model, std::size_t i) {
  const auto row = static_cast<Eigen::Index>(i);
  if (row >= model.A.rows() || model.B(row) != 0.0) return std::nullopt;
  std::optional<std::size_t> rate;
  for (Eigen::Index j = 0; j < model.A.cols(); ++j) {
    const double a = model.A(row, j);
    if (a == 0.0) continue;
    // Central differences of s_j reproduce 1 to rounding only; anything else is dynamics.
    if (rate || std::abs(a - 1.0) > 1e-9) return std::nullopt;
    rate = static_cast<std::size_t>(j);
  }
  return rate;
}

Eigen::MatrixXd care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                              const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd G = B * R.llt().solve(B.transpose());
  return A.transpose() * X + X * A - X * G * X + Q;
}

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q_in, const Eigen::MatrixXd& R_in) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (A.cols() != n || B.rows() != n || Q_in.rows() != n || Q_in.cols() != n || R_in.rows() != m ||
      R_in.cols() != m || n == 0 || m == 0)
    throw UsageError("solve_care: inconsistent sizes (A " + std::to_string(A.rows()) + "x" +
                     std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) + "x" +
                     std::to_string(B.cols()) + ", Q " + std::to_string(Q_in.rows()) + "x" +
                     std::to_string(Q_in.cols()) + ", R " + std::to_string(R_in.rows()) + "x" +
                     std::to_string(R_in.cols()) + ")");
  const Eigen::MatrixXd Q = 0.5 * (Q_in + Q_in.transpose());
  const Eigen::MatrixXd R = 0.5 * (R_in + R_in.transpose());
  const Eigen::LLT<Eigen::MatrixXd> R_llt(R);
  if (R_llt.info() != Eigen::Success) throw UsageError("solve_care: R is not positive definite");
  const Eigen::MatrixXd G = B * R_llt.solve(B.transpose());

  // Hamiltonian; its stable invariant subspace is spanned by [I; X].
  Eigen::MatrixXd Z(2 * n, 2 * n);
  Z << A, -G, -Q, -A.transpose();

  // sign(H) by the Newton iteration Z <- (Z/c + c Z^-1) / 2, c = |det Z|^(1/2n) (Byers 1987).
  constexpr int kMaxIterations = 100;
  constexpr double kTolerance = 1e-13;
  bool converged = false;
  for (int k = 0; k < kMaxIterations && !converged; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    // log|det| from the LU diagonal: no overflow for large or tiny determinants.
    double log_det = 0.0;
    for (Eigen::Index i = 0; i < 2 * n; ++i) log_det += std::log(std::abs(lu.matrixLU()(i, i)));
    if (!std::isfinite(log_det))
      throw RunError(
          "solve_care: the Hamiltonian has eigenvalues on the imaginary axis (is (A, B) "
          "stabilizable and (A, Q) detectable?)");
    const double c = std::exp(log_det / static_cast<double>(2 * n));
    const Eigen::MatrixXd next = 0.5 * (Z / c + c * lu.inverse());
    converged = (next - Z).lpNorm<1>() <= kTolerance * next.lpNorm<1>();
    Z = next;
  }
  if (!converged) throw RunError("solve_care: the sign iteration did not converge");

  // sign(H) [I; X] = -[I; X]  =>  [W12; W22 + I] X = -[I + W11; W21]  (least squares).
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
  rhs << -(I + Z.topLeftCorner(n, n)), -Z.bottomLeftCorner(n, n);
  Eigen::MatrixXd X = lhs.colPivHouseholderQr().solve(rhs);
  X = 0.5 * (X + X.transpose());

  // Newton-Kleinman polish: each step solves one Lyapunov equation; keep it while it helps.
  double residual = relative_residual(A, G, Q, X, care_residual(A, B, Q, R, X));
  for (int k = 0; k < 3 && spectral_abscissa(A - G * X) < 0.0; ++k) {
    const Eigen::MatrixXd K = R_llt.solve(B.transpose() * X);
    const Eigen::MatrixXd candidate = solve_lyapunov(A - B * K, Q + K.transpose() * R * K);
    const double candidate_residual =
        relative_residual(A, G, Q, candidate, care_residual(A, B, Q, R, candidate));
    if (!(candidate_residual < residual)) break;
    X = candidate;
    residual = candidate_residual;
  }

  if (!X.allFinite() || !(residual < 1e-8))
    throw RunError("solve_care: no accurate solution (relative residual " +
                   format_number(residual) + ")");
  const double abscissa = spectral_abscissa(A - G * X);
  if (!(abscissa < 0.0))
    throw RunError("solve_care: the solution does not stabilize A - B K (largest real part " +
                   format_number(abscissa) + ")");
  return X;
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd X = solve_care(A, B, Q, R);
  return R.llt().solve(B.transpose() * X);
}

State diagonal_lqr_gain(const LinearModel& model, const State& q, double r) {
  const Eigen::MatrixXd Q =
      Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())).asDiagonal();
  return to_gain(lqr_gain(model.A, model.B, Q, Eigen::MatrixXd::Constant(1, 1, r)));
}

double spectral_abscissa(const Eigen::MatrixXd& M) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(M, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return solver.eigenvalues().real().maxCoeff();
}

double StateFeedbackLaw::input(const State& s, const Reference& ref) const {
  double feedback = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) feedback += gain[i] * (s[i] - target(i, ref));
  return reference_input(ref) - feedback;
}

std::optional<std::pair<State, double>> steady_state_map(const LinearModel& model,
                                                         std::size_t tracked) {
  const Eigen::Index n = model.A.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = model.A;
  M.topRightCorner(n, 1) = model.B;
  M(n, static_cast<Eigen::Index>(tracked)) = 1.0;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
  rhs(n) = 1.0;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  lu.setThreshold(1e-12);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::VectorXd x = lu.solve(rhs);
  State nx(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) nx[static_cast<std::size_t>(i)] = x(i);
  nx[tracked] = 1.0;  // the constraint row, exactly
  return std::pair{nx, x(n)};
}

StateFeedbackLaw make_state_feedback_law(const PlantShape& shape, const LinearModel& lin,
                                         const State& gain) {
  if (gain.size() != shape.states.size())
    throw UsageError("state feedback: " + std::to_string(gain.size()) + " gains for a plant of " +
                     std::to_string(shape.states.size()) + " states");
  StateFeedbackLaw law{gain,
                       shape.operating_point,
                       shape.operating_input,
                       shape.tracked_state,
                       rate_state(lin, shape.tracked_state),
                       false,
                       State(),
                       0.0};
  // A tracked state the dynamics ignore: shifting it alone is an equilibrium, the law above
  // (kept bit for bit for twsb, cartpole and dc-motor).
  if (lin.A.col(static_cast<Eigen::Index>(shape.tracked_state)).isZero(0.0)) return law;
  if (const auto map = steady_state_map(lin, shape.tracked_state)) {
    law.feedforward = true;
    law.steady_state = map->first;
    law.steady_input = map->second;
  }
  return law;
}

State to_gain(const Eigen::MatrixXd& K) {
  State gain(static_cast<std::size_t>(K.cols()));
  for (Eigen::Index j = 0; j < K.cols(); ++j) gain[static_cast<std::size_t>(j)] = K(0, j);
  return gain;
}

double StateFeedbackController::update(double /*t*/, const State& s, const Reference& ref) {
  return law_.input(s, ref);
}

}  // namespace tuner
