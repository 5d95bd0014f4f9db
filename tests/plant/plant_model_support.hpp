#pragma once
// Helpers for the physics tests of the bundled plants: integrating a step function over time,
// Jacobians by central differences, the convergence ratio of an integrator, eigenvalues.
//
// A "step" is any callable (const Vec<N>& s, double dt) -> Vec<N>; a "rate" is any callable
// (const Vec<N>& s) -> Vec<N>.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace tuner::testing {

template <std::size_t N>
using Vec = std::array<double, N>;

// ds/dt = rate(s) of a model's equations for a held input u and disturbance d (a Model has
// kStates and rates(s, u, d, ds): plugins/*/*_model.hpp).
template <class Model>
auto rate_of(const Model& model, double u, double d = 0.0) {
  return [model, u, d](const Vec<Model::kStates>& s) {
    Vec<Model::kStates> ds;
    model.rates(s.data(), u, d, ds.data());
    return ds;
  };
}

// The state after `seconds` of steps of dt (seconds a multiple of dt).
template <std::size_t N, class Step>
Vec<N> integrate(const Step& step, Vec<N> s, double dt, double seconds) {
  const long steps = std::lround(seconds / dt);
  for (long k = 0; k < steps; ++k) s = step(s, dt);
  return s;
}

template <std::size_t N>
double max_abs_difference(const Vec<N>& a, const Vec<N>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < N; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// err(dt) / err(dt/2) of the state after `seconds`, err measured against a run at dt/64: 16 for
// a fourth-order method in its asymptotic range.
template <std::size_t N, class Step>
double convergence_ratio(const Step& step, const Vec<N>& s0, double dt, double seconds) {
  const Vec<N> reference = integrate(step, s0, dt / 64.0, seconds);
  const double coarse = max_abs_difference(integrate(step, s0, dt, seconds), reference);
  const double fine = max_abs_difference(integrate(step, s0, dt / 2.0, seconds), reference);
  return coarse / fine;
}

// d rate / d s at s0 by central differences (step 1e-6 * max(1, |s_i|)).
template <std::size_t N, class Rate>
Eigen::Matrix<double, int(N), int(N)> jacobian(const Rate& rate, const Vec<N>& s0) {
  Eigen::Matrix<double, int(N), int(N)> A;
  for (std::size_t j = 0; j < N; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(s0[j]));
    Vec<N> up = s0, down = s0;
    up[j] += h;
    down[j] -= h;
    const Vec<N> fu = rate(up), fd = rate(down);
    for (std::size_t i = 0; i < N; ++i) A(int(i), int(j)) = (fu[i] - fd[i]) / (2.0 * h);
  }
  return A;
}

// Largest |energy(s(t)) - energy(s(0))| over `seconds` of RK4 steps of dt of ds/dt = rate(s).
template <std::size_t N, class Rate, class Energy>
double max_energy_drift(const Rate& rate, const Energy& energy, Vec<N> s, double dt,
                        double seconds);

// Eigenvalues sorted by real part, then imaginary part.
template <class Matrix>
std::vector<std::complex<double>> sorted_eigenvalues(const Matrix& A) {
  const auto values = Eigen::EigenSolver<Matrix>(A).eigenvalues();
  std::vector<std::complex<double>> v(values.data(), values.data() + values.size());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

// Classic RK4 of ds/dt = rate(s): the formula of tuner::rk4_step, for checking the models'
// equations before they are wrapped as plants.
template <std::size_t N, class Rate>
Vec<N> rk4(const Rate& rate, const Vec<N>& s, double dt) {
  const auto axpy = [&s](double h, const Vec<N>& k) {
    Vec<N> r;
    for (std::size_t i = 0; i < N; ++i) r[i] = s[i] + h * k[i];
    return r;
  };
  const Vec<N> k1 = rate(s);
  const Vec<N> k2 = rate(axpy(0.5 * dt, k1));
  const Vec<N> k3 = rate(axpy(0.5 * dt, k2));
  const Vec<N> k4 = rate(axpy(dt, k3));
  Vec<N> next;
  for (std::size_t i = 0; i < N; ++i)
    next[i] = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

template <std::size_t N, class Rate, class Energy>
double max_energy_drift(const Rate& rate, const Energy& energy, Vec<N> s, double dt,
                        double seconds) {
  const double e0 = energy(s);
  double drift = 0.0;
  for (long k = 0; k < std::lround(seconds / dt); ++k) {
    s = rk4(rate, s, dt);
    drift = std::max(drift, std::abs(energy(s) - e0));
  }
  return drift;
}

}  // namespace tuner::testing
