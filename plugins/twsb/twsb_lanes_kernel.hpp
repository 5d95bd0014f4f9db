#pragma once
// The twsb lane kernels for one xsimd architecture A; included only by twsb_lanes_<isa>.cpp,
// each compiled for its instruction set. Everything here is a template on A or local to the
// including file, and the kernels see plain arrays (no engine type's inline member, which the
// linker could share between files compiled for different sets), so no function compiled for a
// wider set can stand in for a narrower one.
#include <cstddef>
#include <xsimd/xsimd.hpp>

#include "lane_sincos.hpp"
#include "twsb_lanes.hpp"

namespace tuner::twsb {
namespace {

template <class A>
struct TwsbLaneMath {
  using B = xsimd::batch<double, A>;
  struct Vector {
    B x, x_dot, theta, theta_dot;
  };
  struct Accelerations {
    B x_dd, theta_dd;
  };

  // TwsbPlant::accelerations and solve, operation for operation.
  static Accelerations accelerations(const TwsbLaneCoefficients& c, const Vector& s, B u, B force,
                                     B sin_t, B cos_t, B coupling, B inverse_det) {
    const B drive = u - B(c.back_emf_rate) * s.x_dot;
    const B rhs_x =
        B(c.wheel_force_gain) * drive + B(c.m_lg) * s.theta_dot * s.theta_dot * sin_t + force;
    const B rhs_theta =
        -(B(c.torque_gain) * drive) + B(c.gravity_torque) * sin_t + force * B(c.Z) * cos_t;
    return solve(c, rhs_x, rhs_theta, coupling, inverse_det);
  }

  static Accelerations solve(const TwsbLaneCoefficients& c, B rhs_x, B rhs_theta, B coupling,
                             B inverse_det) {
    return {(rhs_x * B(c.a22) - coupling * rhs_theta) * inverse_det,
            (B(c.a11) * rhs_theta - coupling * rhs_x) * inverse_det};
  }

  // Inlined into step's four stages (a call per stage would pass its vectors through memory).
  [[gnu::always_inline]] static Vector rates(const TwsbLaneCoefficients& c, const Vector& s, B u,
                                             B force) {
    const auto [sin_t, cos_t] = lanes::sincos(s.theta);
    const B coupling = B(c.m_lg) * cos_t;
    const B inverse_det = B(1.0) / (B(c.a11_a22) - coupling * coupling);
    const Accelerations a = accelerations(c, s, u, force, sin_t, cos_t, coupling, inverse_det);
    return {s.x_dot, a.x_dd, s.theta_dot, a.theta_dd};
  }

  // s + h k, element by element (rk4_step's axpy).
  static Vector axpy(const Vector& s, B h, const Vector& k) {
    return {s.x + h * k.x, s.x_dot + h * k.x_dot, s.theta + h * k.theta,
            s.theta_dot + h * k.theta_dot};
  }
  static B combine(B s, B dt6, B k1, B k2, B k3, B k4) {
    return s + dt6 * (k1 + B(2.0) * k2 + B(2.0) * k3 + k4);
  }

  // Row i of a lane state starts at rows + i * kLaneWidth (LaneState's layout).
  static Vector load(const double* rows, std::size_t l) {
    return {B::load_aligned(rows + l), B::load_aligned(rows + kLaneWidth + l),
            B::load_aligned(rows + 2 * kLaneWidth + l), B::load_aligned(rows + 3 * kLaneWidth + l)};
  }
  static void store(const Vector& v, double* rows, std::size_t l) {
    v.x.store_aligned(rows + l);
    v.x_dot.store_aligned(rows + kLaneWidth + l);
    v.theta.store_aligned(rows + 2 * kLaneWidth + l);
    v.theta_dot.store_aligned(rows + 3 * kLaneWidth + l);
  }

  // rk4_step over rates, B::size lanes at a time.
  static void step(const TwsbLaneCoefficients& c, const double* s, const double* u,
                   const double* disturbance, double dt, double* next) {
    const B half(0.5 * dt), full(dt), dt6(dt / 6.0);
    for (std::size_t l = 0; l < kLaneWidth; l += B::size) {
      const Vector v = load(s, l);
      const B ul = B::load_aligned(u + l);
      const B force = B::load_aligned(disturbance + l);
      const Vector k1 = rates(c, v, ul, force);
      const Vector k2 = rates(c, axpy(v, half, k1), ul, force);
      const Vector k3 = rates(c, axpy(v, half, k2), ul, force);
      const Vector k4 = rates(c, axpy(v, full, k3), ul, force);
      store({combine(v.x, dt6, k1.x, k2.x, k3.x, k4.x),
             combine(v.x_dot, dt6, k1.x_dot, k2.x_dot, k3.x_dot, k4.x_dot),
             combine(v.theta, dt6, k1.theta, k2.theta, k3.theta, k4.theta),
             combine(v.theta_dot, dt6, k1.theta_dot, k2.theta_dot, k3.theta_dot, k4.theta_dot)},
            next, l);
    }
  }

  // TwsbPlant::affine: f at Va = 0, b from the voltage's column of the right-hand side.
  static void affine(const TwsbLaneCoefficients& c, const double* s, const double* disturbance,
                     double* f_rows, double* b_rows) {
    const B zero(0.0);
    for (std::size_t l = 0; l < kLaneWidth; l += B::size) {
      const Vector v = load(s, l);
      const B force = B::load_aligned(disturbance + l);
      const auto [sin_t, cos_t] = lanes::sincos(v.theta);
      const B coupling = B(c.m_lg) * cos_t;
      const B inverse_det = B(1.0) / (B(c.a11_a22) - coupling * coupling);
      const Accelerations f = accelerations(c, v, zero, force, sin_t, cos_t, coupling, inverse_det);
      const Accelerations b =
          solve(c, B(c.wheel_force_gain), -B(c.torque_gain), coupling, inverse_det);
      store({v.x_dot, f.x_dd, v.theta_dot, f.theta_dd}, f_rows, l);
      store({zero, b.x_dd, zero, b.theta_dd}, b_rows, l);
    }
  }
};

template <class A>
TwsbLaneKernels kernels_for(const char* isa) {
  return {isa, &TwsbLaneMath<A>::step, &TwsbLaneMath<A>::affine};
}

}  // namespace
}  // namespace tuner::twsb
