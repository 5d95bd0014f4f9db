#pragma once
// twsb's equations of motion, its RK4 step and its affine model, once, on T = double (the scalar
// plant, twsb.cpp) or T = an xsimd batch of doubles (the lane kernels, twsb_lanes_kernel.hpp): the
// same IEEE operations in the same order on both (every including file builds with
// -ffp-contract=off, and the sin and cos are lane_sincos.hpp's on both), so the scalar path and
// every lane of every instruction set give the same bits.
//
// Everything here is local to the including file (an unnamed namespace), so no function compiled
// for a wider instruction set can stand in for a narrower one at link time.
#include <type_traits>
#include <utility>

#include "lane_sincos.hpp"
#include "scalar_sincos.hpp"
#include "twsb_coefficients.hpp"

namespace tuner::twsb {
namespace {

template <class T>
struct TwsbEquations {
  struct Vector {
    T x, x_dot, theta, theta_dot;
  };
  struct Accelerations {
    T x_dd, theta_dd;
  };

  [[gnu::always_inline]] static std::pair<T, T> sin_cos(const T& theta) {
    if constexpr (std::is_same_v<T, double>)
      return lanes::scalar_sincos(theta);
    else
      return lanes::sincos(theta);
  }

  // [a11 coupling; coupling a22] [x_dd; theta_dd] = [rhs_x; rhs_theta], by Cramer's rule, with
  // coupling = m Lg cos(theta) and inverse_det = 1 / the mass matrix's determinant.
  [[gnu::always_inline]] static Accelerations solve(const TwsbCoefficients& c, T rhs_x, T rhs_theta,
                                                    T coupling, T inverse_det) {
    return {(rhs_x * T(c.a22) - coupling * rhs_theta) * inverse_det,
            (T(c.a11) * rhs_theta - coupling * rhs_x) * inverse_det};
  }

  // What the tilt alone decides: its sin and cos, m Lg cos(theta) and 1 / the mass matrix's
  // determinant (det >= a11 a22 - (m Lg)^2 > 0 for every theta).
  struct Tilt {
    T sin_t, cos_t, coupling, inverse_det;
  };
  [[gnu::always_inline]] static Tilt tilt(const TwsbCoefficients& c, const T& theta) {
    const auto [sin_t, cos_t] = sin_cos(theta);
    const T coupling = T(c.m_lg) * cos_t;
    return {sin_t, cos_t, coupling, T(1.0) / (T(c.a11_a22) - coupling * coupling)};
  }

  [[gnu::always_inline]] static Accelerations accelerations(const TwsbCoefficients& c,
                                                            const Vector& s, T u, T force,
                                                            const Tilt& at) {
    // The motors' voltage minus their back-EMF (V); the torque of both on the wheels is
    // torque_gain times it, and its reaction acts on the body.
    const T drive = u - T(c.back_emf_rate) * s.x_dot;
    // Lagrange, theta from upright: gravity enters with +sin, the paper's Eq. 6 has the hanging
    // pendulum's sign. The disturbance is the horizontal force on the body (N), Z above the axle.
    const T rhs_x =
        T(c.wheel_force_gain) * drive + T(c.m_lg) * s.theta_dot * s.theta_dot * at.sin_t + force;
    const T rhs_theta =
        -(T(c.torque_gain) * drive) + T(c.gravity_torque) * at.sin_t + force * T(c.Z) * at.cos_t;
    return solve(c, rhs_x, rhs_theta, at.coupling, at.inverse_det);
  }

  // ds/dt at (s, u, force).
  [[gnu::always_inline]] static Vector rates(const TwsbCoefficients& c, const Vector& s, T u,
                                             T force) {
    const Tilt at = tilt(c, s.theta);
    const Accelerations a = accelerations(c, s, u, force, at);
    return {s.x_dot, a.x_dd, s.theta_dot, a.theta_dd};
  }

  // One classic RK4 step with u and force held: rk4_step's (tuner/plant.hpp) operations in its
  // order, on named values that stay in registers (rk4_step over a 4-array costs 1.5 times this).
  [[gnu::always_inline]] static Vector rk4(const TwsbCoefficients& c, const Vector& s, T u, T force,
                                           double dt) {
    const auto axpy = [&s](T h, const Vector& k) {
      return Vector{s.x + h * k.x, s.x_dot + h * k.x_dot, s.theta + h * k.theta,
                    s.theta_dot + h * k.theta_dot};
    };
    const auto combine = [](T y, T h, T k1, T k2, T k3, T k4) {
      return y + h * (k1 + T(2.0) * k2 + T(2.0) * k3 + k4);
    };
    const T half(0.5 * dt), full(dt), sixth(dt / 6.0);
    const Vector k1 = rates(c, s, u, force);
    const Vector k2 = rates(c, axpy(half, k1), u, force);
    const Vector k3 = rates(c, axpy(half, k2), u, force);
    const Vector k4 = rates(c, axpy(full, k3), u, force);
    return {combine(s.x, sixth, k1.x, k2.x, k3.x, k4.x),
            combine(s.x_dot, sixth, k1.x_dot, k2.x_dot, k3.x_dot, k4.x_dot),
            combine(s.theta, sixth, k1.theta, k2.theta, k3.theta, k4.theta),
            combine(s.theta_dot, sixth, k1.theta_dot, k2.theta_dot, k3.theta_dot, k4.theta_dot)};
  }

  // The affine model ds/dt = f + b Va: the voltage enters only through drive, linearly, so f is
  // the solution at Va = 0 (rates' expressions, so its bits) and b the solution for the voltage's
  // own column of the right-hand side, d(rhs)/dVa = [torque_gain/r; -torque_gain] (exact, where a
  // difference of the solutions at Va = 1 and 0 rounds).
  struct Affine {
    Vector f, b;
  };
  [[gnu::always_inline]] static Affine affine(const TwsbCoefficients& c, const Vector& s, T force) {
    const Tilt at = tilt(c, s.theta);
    const T zero(0.0);
    const Accelerations f = accelerations(c, s, zero, force, at);
    const Accelerations b =
        solve(c, T(c.wheel_force_gain), -T(c.torque_gain), at.coupling, at.inverse_det);
    return {{s.x_dot, f.x_dd, s.theta_dot, f.theta_dd}, {zero, b.x_dd, zero, b.theta_dd}};
  }
};

}  // namespace
}  // namespace tuner::twsb
