#pragma once
// The twsb lane kernels for one xsimd architecture A; included only by twsb_lanes_<isa>.cpp,
// each compiled for its instruction set. Everything here is a template on A or local to the
// including file, and the kernels see plain arrays (no engine type's inline member, which the
// linker could share between files compiled for different sets), so no function compiled for a
// wider set can stand in for a narrower one.
#include <cstddef>
#include <xsimd/xsimd.hpp>

#include "twsb_equations.hpp"
#include "twsb_lanes.hpp"

namespace tuner::twsb {
namespace {

template <class A>
struct TwsbLaneMath {
  using B = xsimd::batch<double, A>;
  using Equations = TwsbEquations<B>;
  using Vector = typename Equations::Vector;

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

  // The RK4 step, B::size lanes at a time.
  static void step(const TwsbCoefficients& c, const double* s, const double* u,
                   const double* disturbance, double dt, double* next) {
    for (std::size_t l = 0; l < kLaneWidth; l += B::size)
      store(Equations::rk4(c, load(s, l), B::load_aligned(u + l), B::load_aligned(disturbance + l),
                           dt),
            next, l);
  }

  // The affine model, B::size lanes at a time.
  static void affine(const TwsbCoefficients& c, const double* s, const double* disturbance,
                     double* f_rows, double* b_rows) {
    for (std::size_t l = 0; l < kLaneWidth; l += B::size) {
      const auto model = Equations::affine(c, load(s, l), B::load_aligned(disturbance + l));
      store(model.f, f_rows, l);
      store(model.b, b_rows, l);
    }
  }
};

template <class A>
TwsbLaneKernels kernels_for(const char* isa) {
  return {isa, &TwsbLaneMath<A>::step, &TwsbLaneMath<A>::affine};
}

}  // namespace
}  // namespace tuner::twsb
